#pragma once
// How a simulated run sets each frame's exposure without an oracle. A trial's camera gets its
// exposure from the tracker's controller (closed loop: the frame just taken decides the next
// one's exposure) or from an operator's fixed schedule (this exposure from this frame on); the
// exposure picked from the true pose (SceneRenderer::autoExposure_us) is an oracle no camera
// has, kept only as an explicit choice for comparisons.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "docksight/frame.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

// From frame `from_frame` (0-based, of the written sequence) on, the exposure is `exposure_us`.
struct ExposureStep final {
  std::size_t from_frame = 0;
  double exposure_us = 0.0;
};

// An operator's schedule: steps in increasing frame order, the first from frame 0.
class ExposureSchedule final {
 public:
  // CSV text with the header `from_frame,exposure_us` and one step per line; `#` starts a
  // comment line. Refused, with the line named: a missing or other header, a non-integer frame,
  // frames not strictly increasing or not starting at 0, an exposure outside [min_us, max_us].
  static Result<ExposureSchedule> parse(const std::string& text, const std::string& context, double min_us,
                                        double max_us);
  static Result<ExposureSchedule> load(const std::string& path, double min_us, double max_us);

  double exposureAt_us(std::size_t frame_index) const;
  const std::vector<ExposureStep>& steps() const { return steps_; }

 private:
  std::vector<ExposureStep> steps_;
};

// Closed-loop exposure: sees every rendered frame (with the exposure it was taken at) and
// returns the exposure for the next frame, or empty to keep the current one.
using ExposureFeedback = std::function<std::optional<double>(const Frame&)>;

}  // namespace docksight::core
