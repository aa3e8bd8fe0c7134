// truth.csv against the shipped five-LED model: the CSV parser, then the truth table's checks.
// Accepted rows carry a finite pose and one LED entry per model LED.
#include <cstdlib>
#include <string>

#include "docksight/io/csv.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/io/sequence.hpp"
#include "fuzz_target.hpp"

using namespace docksight;

namespace {

const core::UuvModel& model() {
  static const core::UuvModel uuv = [] {
    auto loaded = core::loadUuvModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/iver2-5led.json");
    if (!loaded) {
      std::fprintf(stderr, "fuzz_truth_csv: %s\n", loaded.status().message().c_str());
      std::abort();
    }
    return std::move(loaded).value();
  }();
  return uuv;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const core::UuvModel& uuv = model();
  auto table = core::parseCsv(fuzz::text(data, size), "truth.csv");
  if (!table) return 0;
  auto truth = core::truthFromCsv(table.value(), uuv, "truth.csv");
  if (!truth) return 0;
  for (const auto& [frame, row] : truth.value()) {
    fuzz::require(double(frame) <= core::kMaxFrameNumber, "truth frame numbers within the limit");
    fuzz::require(row.pose.isFinite(), "accepted truth poses are finite");
    fuzz::require(row.leds.size() == uuv.leds.size(), "one truth entry per model LED");
  }
  return 0;
}
