#pragma once
// The "multi-camera" solver: core::solveMultiCameraPose with its options bound to the schema
// of metadata.json. A single-camera input is the rig of that one camera at the origin.
#include "docksight/interfaces/plugin_factory.hpp"
#include "docksight/parameter_binding.hpp"
#include "docksight/pose/multi_camera_pose.hpp"

namespace docksight::plugins::multi_camera {

const core::ParameterBinder<core::MultiCameraPoseOptions>& multiCameraParameterBinder();

class MultiCameraPoseSolver final : public core::PoseSolver {
 public:
  MultiCameraPoseSolver();

  core::Status setParameters(const core::ParameterSet& parameters) override;
  core::Result<core::PoseSolution> solve(const core::SolverInput& input) override;
  bool solvesMultiCamera() const override { return true; }
  core::Result<core::PoseSolution> solveMultiCamera(const core::MultiCameraSolverInput& input) override;

 private:
  core::MultiCameraPoseOptions options_;
};

class MultiCameraSolverFactory final : public core::SolverFactoryOf<MultiCameraPoseSolver> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_POSE_SOLVER_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::PoseSolverFactory)
};

}  // namespace docksight::plugins::multi_camera
