#include "docksight/pipeline/pipeline_settings.hpp"

namespace docksight::core {

const ParameterBinder<PipelineSettings>& pipelineParameterBinder() {
  using Declare = ParameterDeclarations<PipelineSettings>;
  static const ParameterBinder<PipelineSettings> binder({
      Declare::choice("mode",
                      ParameterField<PipelineSettings>::choice(
                          &PipelineSettings::mode,
                          {{"tracking", PipelineMode::Tracking}, {"single_frame", PipelineMode::SingleFrame}}),
                      "tracking",
                      "tracking: only the tracker's confirmed LEDs are identified; single_frame: every frame on its "
                      "own (no tracker, no prior pose, no warm start)"),
      Declare::real("single_frame_min_certainty", &PipelineSettings::single_frame_min_certainty, 0.3, 0.0, 1.0, "",
                    "single_frame mode: the least certainty a detection needs to be identified"),
      Declare::real("search_pose_max_age_s", &PipelineSettings::search_pose_max_age_s, 0.5, 0.0, 60.0, "s",
                    "active search: the last 6-DOF pose predicts where the LEDs are for this long after it was "
                    "solved (0: off)"),
      Declare::real("three_led_max_jump_fraction", &PipelineSettings::three_led_max_jump_fraction, 0.1, 0.0, 10.0, "",
                    "a three-LED pose further than this fraction of the range from the last pose of four or more "
                    "LEDs (plus three_led_max_speed_m_s times its age) is a wrong root or identity: not valid"),
      Declare::real("three_led_max_speed_m_s", &PipelineSettings::three_led_max_speed_m_s, 2.0, 0.0, 1000.0, "m/s",
                    "the fastest the UUV and camera close or part, for the three-LED check"),
      Declare::integer("search_min_leds", &PipelineSettings::search_min_leds, 4, 3, 64, "LEDs",
                       "active search: only a pose solved from at least this many LEDs, and not ambiguous, predicts "
                       "where the LEDs are (three fit a wrong P3P root exactly, which would then vouch for wrong "
                       "tracks)"),
      Declare::real("search_hull_margin_m", &PipelineSettings::search_hull_margin_m, 0.02, 0.0, 1.0, "m",
                    "active search: only LEDs whose line of sight clears the hull by this much are searched for "
                    "(one just behind the silhouette shows a glow, not its centre)"),
      Declare::real("search_image_margin_px", &PipelineSettings::search_image_margin_px, 4.0, 0.0, 1000.0, "px",
                    "active search: only LEDs predicted at least this far inside the image are searched for"),
      Declare::integer("noise_scale_window_frames", &PipelineSettings::noise_scale_window_frames, 50, 0, 10000,
                       "frames",
                       "tracking mode: each pose carries the pixel noise learned from the residuals of the poses "
                       "of four or more LEDs in this many recent frames, as a variance factor on the blob-size "
                       "guess, for a filter's measurement noise (0: off, factor 1)"),
      Declare::integer("noise_scale_min_dof", &PipelineSettings::noise_scale_min_dof, 20, 1, 100000, "",
                       "the residual degrees of freedom (2n - 6 per pose of n LEDs) pooled before the learned "
                       "pixel noise replaces the guess"),
      Declare::real("rig_max_misfit_increase_px", &PipelineSettings::rig_max_misfit_increase_px, 1.0, 0.0, 100.0,
                    "px",
                    "a rig (process --rig): a camera whose own pose fits four or more of its LEDs, and whose RMS "
                    "misfit under the rig's joint pose is larger than that by more than this, disagrees with the "
                    "other cameras (a wrong identity in one of them): the rig's pose is then the one camera's "
                    "nearest the rig's last pose, or none (0: no check)"),
  });
  return binder;
}

}  // namespace docksight::core
