#pragma once
// The "homing" solver: only the bearing and elevation of one LED, whatever the LED count.
#include <string>

#include "docksight/interfaces/plugin_factory.hpp"
#include "docksight/parameter_binding.hpp"

namespace docksight::plugins::homing {

// Each member is a parameter of metadata.json.
struct HomingOptions final {
  std::string homing_led_id;  // empty: the UUV model's homing LED
};

const core::ParameterBinder<HomingOptions>& homingParameterBinder();

class HomingSolver final : public core::PoseSolver {
 public:
  HomingSolver();

  core::Status setParameters(const core::ParameterSet& parameters) override;
  core::Result<core::PoseSolution> solve(const core::SolverInput& input) override;

 private:
  HomingOptions options_;
};

class HomingSolverFactory final : public core::SolverFactoryOf<HomingSolver> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_POSE_SOLVER_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::PoseSolverFactory)
};

}  // namespace docksight::plugins::homing
