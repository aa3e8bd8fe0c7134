#include "barge_scenario.hpp"
#include "docking_scenario.hpp"
#include "docksight/simulator/scenario.hpp"
#include "scenario_defaults.hpp"
#include "pool_scenario.hpp"
#include "ring_scenario.hpp"
#include "static_scenario.hpp"

namespace docksight::core {

std::vector<std::string> scenarioNames() {
  return {"docking", "docking-5ma", "barge", "static", "pool", "pool-white", "pool-green", "ring"};
}

std::optional<ScenarioModels> scenarioModels(const std::string& name) {
  if (name == "pool") return ScenarioModels{simulator::kPoolCameraModel, "models/dock-ring-8blue.json"};
  if (name == "pool-white") return ScenarioModels{simulator::kPoolCameraModel, "models/dock-ring-8white.json"};
  if (name == "pool-green") return ScenarioModels{simulator::kPoolCameraModel, "models/dock-ring-8green.json"};
  if (name == "ring") return ScenarioModels{simulator::kRingCameraModel, simulator::kRingModel};
  return std::nullopt;
}

Result<std::unique_ptr<Scenario>> makeScenario(const std::string& name, const ScenarioOptions& options) {
  if (auto why = simulator::commonOptionsProblem(options)) return Status::error("scenario " + name + ": " + *why);
  std::unique_ptr<Scenario> scenario;
  if (name == "docking") {
    scenario = std::make_unique<simulator::DockingScenario>(name, options, simulator::kDockingLedCurrent_mA);
  } else if (name == "docking-5ma") {
    scenario = std::make_unique<simulator::DockingScenario>(name, options, simulator::kDockingLowLedCurrent_mA);
  } else if (name == "barge") {
    scenario = std::make_unique<simulator::BargeScenario>(options);
  } else if (name == "static") {
    scenario = std::make_unique<simulator::StaticScenario>(options);
  } else if (name == "pool" || name == "pool-white" || name == "pool-green") {
    scenario = std::make_unique<simulator::PoolScenario>(name, options);
  } else if (name == "ring") {
    scenario = std::make_unique<simulator::RingScenario>(options);
  } else {
    std::string known;
    for (const std::string& candidate : scenarioNames()) known += (known.empty() ? "" : ", ") + candidate;
    return Status::error("unknown scenario '" + name + "' (known: " + known + ")");
  }
  // The conditions every frame will carry must be renderable.
  if (const auto first = scenario->sample(0)) {
    // Scenarios set no per-LED lists, so the LED count does not matter here.
    if (auto why = first->conditions.validate(0)) {
      return Status::error("scenario " + name + ": " + *why);
    }
  }
  return scenario;
}

bool scenarioHasOperator(const std::string& name) {
  ScenarioOptions options;
  options.frames = 1;
  auto scenario = makeScenario(name, options);
  return scenario && scenario.value()->operatorReference(0).has_value();
}

}  // namespace docksight::core
