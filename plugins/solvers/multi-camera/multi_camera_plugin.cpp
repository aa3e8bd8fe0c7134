#include "multi_camera_plugin.hpp"

#include "docksight/pose/homing.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "plugin_metadata.hpp"

namespace docksight::plugins::multi_camera {

const core::ParameterBinder<core::MultiCameraPoseOptions>& multiCameraParameterBinder() {
  using O = core::MultiCameraPoseOptions;
  using Lsq = core::WattLsqOptions;
  static const core::ParameterBinder<O> binder(
      core::schemaFromMetadataJson(kMetadataJson),
      {{"step_tolerance_rad", {&O::lsq, &Lsq::step_tolerance_rad}},
       {"max_iterations", {&O::lsq, &Lsq::max_iterations}},
       {"max_newton_step_rad", {&O::lsq, &Lsq::max_newton_step_rad}},
       {"restricted_step", {&O::lsq, &Lsq::allow_restricted_step}},
       {"refine", &O::refine},
       {"refine_max_iterations", {&O::refinement, &core::RefinementOptions::max_iterations}},
       {"max_reprojection_rms_px", &O::max_reprojection_rms_px},
       {"ambiguity_ratio", &O::ambiguity_ratio}});
  return binder;
}

MultiCameraPoseSolver::MultiCameraPoseSolver() : options_(multiCameraParameterBinder().defaults()) {
  options_.solver_id = kPluginId;
}

core::Status MultiCameraPoseSolver::setParameters(const core::ParameterSet& parameters) {
  return multiCameraParameterBinder().update(parameters, options_, kPluginId);
}

core::Result<core::PoseSolution> MultiCameraPoseSolver::solve(const core::SolverInput& input) {
  if (input.correspondences.size() < 3) {
    // One camera with fewer than three LEDs: the direction to the homing LED, as every
    // single-camera solver reports it.
    auto observations = core::preparePoseObservations(input);
    if (!observations) return observations.status();
    return core::solveHoming(*input.camera, *input.uuv, observations.value(), {}, options_.solver_id);
  }
  core::MultiCameraSolverInput rig;
  rig.uuv = input.uuv;
  rig.prior = input.prior;
  core::CameraSightings one;
  one.camera = input.camera;
  one.correspondences = input.correspondences;
  rig.cameras.push_back(std::move(one));
  return core::solveMultiCameraPose(rig, options_);
}

core::Result<core::PoseSolution> MultiCameraPoseSolver::solveMultiCamera(const core::MultiCameraSolverInput& input) {
  return core::solveMultiCameraPose(input, options_);
}

}  // namespace docksight::plugins::multi_camera
