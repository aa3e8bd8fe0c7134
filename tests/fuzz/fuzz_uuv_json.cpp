// uuv.json: the JSON parser, then the UUV model's checks. An accepted model passes its own
// validate(), its homing LED is one of its LEDs, and every LED's flash code can be asked about
// any frame.
#include "docksight/io/json_file.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/uuv_model.hpp"
#include "fuzz_target.hpp"

using namespace docksight;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto json = core::parseJsonObject(fuzz::bytes(data, size), "uuv.json");
  if (!json) return 0;
  auto uuv = core::uuvModelFromJson(json.value(), "uuv.json");
  if (!uuv) return 0;
  const core::UuvModel& model = uuv.value();
  fuzz::require(!model.validate().has_value(), "an accepted UUV model validates");
  fuzz::require(model.homingLedIndex() < model.leds.size(), "the homing LED is one of the model's");
  for (const auto& led : model.leds) {
    fuzz::require(model.indexOf(led.id).has_value(), "every LED is found by its id");
    for (long long frame : {0LL, 1LL, 7LL, 1000003LL}) (void)led.isOnInFrame(frame);
  }
  return 0;
}
