#include "watt_lsq_plugin.hpp"

#include "plugin_metadata.hpp"

namespace docksight::plugins::watt_lsq {

const core::ParameterBinder<core::WattLsqPoseOptions>& wattLsqParameterBinder() {
  using O = core::WattLsqPoseOptions;
  using Lsq = core::WattLsqOptions;
  static const core::ParameterBinder<O> binder(
      core::schemaFromMetadataJson(kMetadataJson),
      {{"step_tolerance_rad", {&O::lsq, &Lsq::step_tolerance_rad}},
       {"max_iterations", {&O::lsq, &Lsq::max_iterations}},
       {"max_newton_step_rad", {&O::lsq, &Lsq::max_newton_step_rad}},
       {"restricted_step", {&O::lsq, &Lsq::allow_restricted_step}},
       {"sort_and_weight", {&O::lsq, &Lsq::sort_and_weight}},
       {"refine", &O::refine},
       {"refine_max_iterations", {&O::refinement, &core::RefinementOptions::max_iterations}},
       {"max_reprojection_rms_px", &O::max_reprojection_rms_px},
       {"ambiguity_ratio", &O::ambiguity_ratio},
       {"homing_led", &O::homing_led_id}});
  return binder;
}

WattLsqPoseSolver::WattLsqPoseSolver() : options_(wattLsqParameterBinder().defaults()) {
  options_.solver_id = kPluginId;
}

core::Status WattLsqPoseSolver::setParameters(const core::ParameterSet& parameters) {
  return wattLsqParameterBinder().update(parameters, options_, kPluginId);
}

core::Result<core::PoseSolution> WattLsqPoseSolver::solve(const core::SolverInput& input) {
  return core::solveWattLsqPose(input, options_);
}

}  // namespace docksight::plugins::watt_lsq
