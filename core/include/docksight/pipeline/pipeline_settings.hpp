#pragma once
// The pipeline's own parameters (owner "pipeline" in the configuration), declared once in
// pipelineParameterBinder()'s table.
#include "docksight/parameter_binding.hpp"

namespace docksight::core {

// How detections reach identification. Tracking (the report's design): only the tracker's
// confirmed tracks, in the Tracking state, with the previous pose as the prior. SingleFrame:
// every frame on its own, as a static test matrix (the barge trials) or a folder of stills is
// scored: no tracker, no stage schedule, no prior pose and no warm start; the most certain
// detections go straight to identification and the solver starts cold.
enum class PipelineMode { Tracking = 1, SingleFrame };

struct PipelineSettings final {
  PipelineMode mode = PipelineMode::Tracking;
  double single_frame_min_certainty{};
  // Active search (the tracker's search_* parameters say how a predicted LED is taken): which
  // pose may predict the LEDs and which LEDs it predicts.
  double search_pose_max_age_s{};
  // A three-LED pose (P3P has up to four roots, and a wrong identity fits exactly) is kept only
  // near the last pose of four or more LEDs: within this fraction of its range plus the distance
  // the UUV can travel since at three_led_max_speed_m_s.
  double three_led_max_jump_fraction{};
  double three_led_max_speed_m_s{};
  // That allowance: how far a three-LED pose may lie from a pose at `reference_range_m` solved
  // `age_s` before (the rig's checks use it too).
  double threeLedAllowedJump_m(double reference_range_m, double age_s) const {
    return three_led_max_jump_fraction * reference_range_m + three_led_max_speed_m_s * (age_s > 0.0 ? age_s : 0.0);
  }
  std::size_t search_min_leds{};
  double search_hull_margin_m{};
  double search_image_margin_px{};
  // The pixel noise learned from the poses' residuals (pixel_noise_scale.hpp): the frames pooled
  // (0: off, the factor stays 1) and the degrees of freedom needed before it is used.
  std::size_t noise_scale_window_frames{};
  std::size_t noise_scale_min_dof{};
  // A rig (process --rig, rig_fusion.hpp): how much worse a camera's own LEDs may fit the rig's
  // joint pose than they fit the camera's own pose before the cameras are taken to disagree.
  double rig_max_misfit_increase_px{};
};

const ParameterBinder<PipelineSettings>& pipelineParameterBinder();

}  // namespace docksight::core
