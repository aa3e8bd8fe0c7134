#include "docksight/ui/session/result_summary.hpp"

#include <cmath>
#include <cstdio>

#include "docksight/units.hpp"

namespace docksight::ui {

std::string summaryLine(const core::FrameResult& result, const core::RunnerCounters& counters, double view_fps) {
  char pose_text[200];
  const auto pose = result.bestPose();
  if (pose) {
    std::snprintf(pose_text, sizeof pose_text,
                  "range %6.2f m  bearing %6.2f  elevation %6.2f  roll %6.1f  pitch %6.1f  yaw %6.1f deg",
                  pose->range_m(), core::radToDeg(pose->bearing_rad()), core::radToDeg(pose->elevation_rad()),
                  core::radToDeg(pose->roll_rad), core::radToDeg(pose->pitch_rad), core::radToDeg(pose->yaw_rad));
  } else if (result.measurement && result.measurement->homing_only) {
    std::snprintf(pose_text, sizeof pose_text, "homing: bearing %6.2f  elevation %6.2f deg",
                  core::radToDeg(result.measurement->bearing_rad), core::radToDeg(result.measurement->elevation_rad));
  } else {
    std::snprintf(pose_text, sizeof pose_text, "no pose (%zu detections)", result.detections.size());
  }
  char exposure_text[32] = "unknown";  // a video file or image folder does not know it
  if (std::isfinite(result.exposure_us)) std::snprintf(exposure_text, sizeof exposure_text, "%.0f us", result.exposure_us);
  char line[400];
  std::snprintf(line, sizeof line, "t=%8.2f s  frame %6llu  %-12s %zu tracked %d identified  %s  exposure %s  "
                "fps %.1f/%.1f/%.1f  dropped %llu",
                result.timestamp_ns * 1e-9, static_cast<unsigned long long>(result.sequence),
                core::toString(result.state).c_str(), result.tracks.size(), result.identifiedLedCount(), pose_text,
                exposure_text, counters.acquisition_fps, counters.processing_fps, view_fps,
                static_cast<unsigned long long>(counters.frames_dropped));
  std::string text = line;
  if (!result.frame) text += "  (no frame)";
  if (counters.source.reported || !counters.source.connected) text += "  source " + core::healthSummary(counters.source);
  return text;
}

}  // namespace docksight::ui
