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
  });
  return binder;
}

}  // namespace docksight::core
