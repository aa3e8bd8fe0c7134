#pragma once
// The "watt-lsq" solver: core::solveWattLsqPose with its options bound to the schema of
// metadata.json.
#include "docksight/interfaces/plugin_factory.hpp"
#include "docksight/parameter_binding.hpp"
#include "docksight/pose/watt_lsq_pose.hpp"

namespace docksight::plugins::watt_lsq {

const core::ParameterBinder<core::WattLsqPoseOptions>& wattLsqParameterBinder();

class WattLsqPoseSolver final : public core::PoseSolver {
 public:
  WattLsqPoseSolver();

  core::Status setParameters(const core::ParameterSet& parameters) override;
  core::Result<core::PoseSolution> solve(const core::SolverInput& input) override;

 private:
  core::WattLsqPoseOptions options_;
};

class WattLsqSolverFactory final : public core::SolverFactoryOf<WattLsqPoseSolver> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_POSE_SOLVER_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::PoseSolverFactory)
};

}  // namespace docksight::plugins::watt_lsq
