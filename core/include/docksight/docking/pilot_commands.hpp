#pragma once
// The operator's flying commands and what each does to the commanded rates: every press
// changes one rate by a step (linear rates in m/s, the yaw rate in deg/s), clamped to the
// rates the simulator accepts; Stop sets every rate to zero. UI-free so that the keyboard, a
// gamepad and the tests share it.
//
//   PilotRateStepper stepper;                     // steps 0.1 m/s and 2 deg/s
//   stepper.apply(PilotCommand::SurgeForward);    // surge 0.1 m/s
//   for (const auto& [name, value] : stepper.changedParameters(before)) runner.setParameter(...)
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "docksight/simulator/manual_pilot.hpp"

namespace docksight::core {

enum class PilotCommand {
  SurgeForward = 1, SurgeAstern, SwayStarboard, SwayPort, HeaveDown, HeaveUp, YawStarboard, YawPort, Stop
};
std::string toString(PilotCommand command);

// The simulator source's parameter each rate is sent as.
inline constexpr const char* kSurgeParameter = "pilot_surge_mps";
inline constexpr const char* kSwayParameter = "pilot_sway_mps";
inline constexpr const char* kHeaveParameter = "pilot_heave_mps";
inline constexpr const char* kYawRateParameter = "pilot_yaw_rate_dps";

class PilotRateStepper final {
 public:
  PilotRateStepper() = default;

  // Changes the rates by one step; returns true when any rate changed.
  bool apply(PilotCommand command);
  const PilotRates& rates() const { return rates_; }
  void setRates(const PilotRates& rates);

  // Non-finite or non-positive steps are ignored.
  void setLinearStep(double step_mps);
  void setYawStep(double step_dps);
  double linearStep() const { return linear_step_mps_; }
  double yawStep() const { return yaw_step_dps_; }
  // The largest magnitude each kind of rate may have (the simulator schema's maxima).
  void setLimits(double max_linear_mps, double max_yaw_rate_dps);

  // The rates that differ from `before`, as (simulator parameter name, value).
  std::vector<std::pair<std::string, double>> changedParameters(const PilotRates& before) const;

 private:
  double clampLinear(double value) const;
  double clampYaw(double value) const;

  PilotRates rates_;
  double linear_step_mps_ = 0.1;
  double yaw_step_dps_ = 2.0;
  double max_linear_mps_ = 3.0;
  double max_yaw_rate_dps_ = 45.0;
};

}  // namespace docksight::core
