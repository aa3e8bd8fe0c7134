#include "homing_plugin.hpp"

#include "docksight/pose/homing.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "plugin_metadata.hpp"

namespace docksight::plugins::homing {

const core::ParameterBinder<HomingOptions>& homingParameterBinder() {
  static const core::ParameterBinder<HomingOptions> binder(core::schemaFromMetadataJson(kMetadataJson),
                                                           {{"homing_led", &HomingOptions::homing_led_id}});
  return binder;
}

HomingSolver::HomingSolver() : options_(homingParameterBinder().defaults()) {}

core::Status HomingSolver::setParameters(const core::ParameterSet& parameters) {
  return homingParameterBinder().update(parameters, options_, kPluginId);
}

core::Result<core::PoseSolution> HomingSolver::solve(const core::SolverInput& input) {
  auto obs = core::preparePoseObservations(input);
  if (!obs) return obs.status();
  return core::solveHoming(*input.camera, *input.uuv, obs.value(), options_.homing_led_id, kPluginId);
}

}  // namespace docksight::plugins::homing
