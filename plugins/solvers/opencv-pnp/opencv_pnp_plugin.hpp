#pragma once
// The "opencv-pnp" solver: cv::solvePnP with the method as a parameter, run on the report's
// (P, Q) (identity camera matrix) so that it sees exactly what watt-lsq sees.
#include <string>

#include "docksight/interfaces/plugin_factory.hpp"
#include "docksight/parameter_binding.hpp"

namespace docksight::plugins::opencv_pnp {

enum class PnpMethod { Sqpnp = 1, Epnp, Iterative, Ap3p, Ippe };

// Each member is a parameter of metadata.json.
struct OpenCvPnpOptions final {
  PnpMethod method = PnpMethod::Sqpnp;
  bool refine{};
  double max_reprojection_rms_px{};
  double ambiguity_ratio{};
  std::string homing_led_id;  // empty: the UUV model's homing LED
};

const core::ParameterBinder<OpenCvPnpOptions>& openCvPnpParameterBinder();

class OpenCvPnpSolver final : public core::PoseSolver {
 public:
  OpenCvPnpSolver();

  core::Status setParameters(const core::ParameterSet& parameters) override;
  core::Result<core::PoseSolution> solve(const core::SolverInput& input) override;

 private:
  OpenCvPnpOptions options_;
};

class OpenCvPnpSolverFactory final : public core::SolverFactoryOf<OpenCvPnpSolver> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_POSE_SOLVER_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::PoseSolverFactory)
};

}  // namespace docksight::plugins::opencv_pnp
