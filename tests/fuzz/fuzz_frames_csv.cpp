// frames.csv of a sequence directory: the CSV parser, then the frame table's checks. Accepted
// rows are in order and every value within the limits the sequence reader promises.
#include <cmath>

#include "docksight/io/csv.hpp"
#include "docksight/io/sequence.hpp"
#include "fuzz_target.hpp"

using namespace docksight;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto table = core::parseCsv(fuzz::text(data, size), "frames.csv");
  if (!table) return 0;
  auto frames = core::framesFromCsv(table.value(), "frames.csv");
  if (!frames) return 0;
  for (std::size_t i = 0; i < frames.value().size(); ++i) {
    const auto& frame = frames.value()[i];
    fuzz::require(double(frame.frame) <= core::kMaxFrameNumber, "frame numbers within the limit");
    fuzz::require(std::isfinite(frame.timestamp_s) && std::fabs(frame.timestamp_s) <= core::kMaxTimestamp_s,
                  "timestamps within the limit");
    fuzz::require(frame.exposure_us >= 0.0 && frame.exposure_us <= core::kMaxExposure_us, "exposure within the limit");
    fuzz::require(frame.gain_db >= core::kMinGain_db && frame.gain_db <= core::kMaxGain_db, "gain within the limit");
    if (i > 0) {
      const auto& previous = frames.value()[i - 1];
      fuzz::require(frame.frame > previous.frame, "frame numbers increase");
      fuzz::require(frame.timestamp_s >= previous.timestamp_s, "timestamps do not go back");
    }
  }
  return 0;
}
