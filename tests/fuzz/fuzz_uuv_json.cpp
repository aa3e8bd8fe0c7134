// uuv.json: the JSON parser, then the UUV model's checks. An accepted model passes its own
// validate(), its homing LED is one of its LEDs, and every LED's flash code can be asked about
// any frame; its position deviations are usable, and its LEDs survive a save unchanged.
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
    if (led.position_sigma_m)
      fuzz::require(led.position_sigma_m->allFinite() && led.position_sigma_m->minCoeff() >= 0.0,
                    "position deviations are finite and non-negative");
  }
  const QJsonObject saved = core::uuvModelToJson(model);
  auto back = core::uuvModelFromJson(saved, "saved uuv.json");
  fuzz::require(back.isOk(), "a saved UUV model loads back");
  // Positions and deviations exactly (a direction is normalised again on reading, to the last bit).
  fuzz::require(back->leds.size() == model.leds.size(), "a saved UUV model keeps its LEDs");
  for (std::size_t i = 0; i < model.leds.size(); ++i) {
    const core::Led& a = model.leds[i];
    const core::Led& b = back->leds[i];
    fuzz::require(a.id == b.id && a.position_m == b.position_m, "a saved LED reads back unchanged");
    fuzz::require(a.position_sigma_m.has_value() == b.position_sigma_m.has_value() &&
                      (!a.position_sigma_m || *a.position_sigma_m == *b.position_sigma_m),
                  "a saved LED's position deviations read back unchanged");
  }
  return 0;
}
