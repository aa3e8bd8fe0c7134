#include "docksight/docking/pilot_commands.hpp"

#include <algorithm>
#include <cmath>

namespace docksight::core {

std::string toString(PilotCommand command) {
  switch (command) {
    case PilotCommand::SurgeForward: return "surge forward";
    case PilotCommand::SurgeAstern: return "surge astern";
    case PilotCommand::SwayStarboard: return "sway starboard";
    case PilotCommand::SwayPort: return "sway port";
    case PilotCommand::HeaveDown: return "heave down";
    case PilotCommand::HeaveUp: return "heave up";
    case PilotCommand::YawStarboard: return "yaw starboard";
    case PilotCommand::YawPort: return "yaw port";
    case PilotCommand::Stop: return "stop";
  }
  return "unknown";
}

namespace {

// Steps of 0.1 accumulate binary rounding; the shown and sent rate is kept on a 1e-6 grid.
double tidy(double value) { return std::round(value * 1e6) / 1e6; }

}  // namespace

double PilotRateStepper::clampLinear(double value) const { return tidy(std::clamp(value, -max_linear_mps_, max_linear_mps_)); }
double PilotRateStepper::clampYaw(double value) const { return tidy(std::clamp(value, -max_yaw_rate_dps_, max_yaw_rate_dps_)); }

bool PilotRateStepper::apply(PilotCommand command) {
  const PilotRates before = rates_;
  switch (command) {
    case PilotCommand::SurgeForward: rates_.surge_mps = clampLinear(rates_.surge_mps + linear_step_mps_); break;
    case PilotCommand::SurgeAstern: rates_.surge_mps = clampLinear(rates_.surge_mps - linear_step_mps_); break;
    case PilotCommand::SwayStarboard: rates_.sway_mps = clampLinear(rates_.sway_mps + linear_step_mps_); break;
    case PilotCommand::SwayPort: rates_.sway_mps = clampLinear(rates_.sway_mps - linear_step_mps_); break;
    case PilotCommand::HeaveDown: rates_.heave_mps = clampLinear(rates_.heave_mps + linear_step_mps_); break;
    case PilotCommand::HeaveUp: rates_.heave_mps = clampLinear(rates_.heave_mps - linear_step_mps_); break;
    case PilotCommand::YawStarboard: rates_.yaw_rate_dps = clampYaw(rates_.yaw_rate_dps + yaw_step_dps_); break;
    case PilotCommand::YawPort: rates_.yaw_rate_dps = clampYaw(rates_.yaw_rate_dps - yaw_step_dps_); break;
    case PilotCommand::Stop: rates_ = PilotRates{}; break;
  }
  return !(rates_ == before);
}

void PilotRateStepper::setRates(const PilotRates& rates) {
  rates_ = PilotRates{.surge_mps = clampLinear(rates.surge_mps),
                      .sway_mps = clampLinear(rates.sway_mps),
                      .heave_mps = clampLinear(rates.heave_mps),
                      .yaw_rate_dps = clampYaw(rates.yaw_rate_dps)};
}

void PilotRateStepper::setLinearStep(double step_mps) {
  if (std::isfinite(step_mps) && step_mps > 0.0) linear_step_mps_ = step_mps;
}

void PilotRateStepper::setYawStep(double step_dps) {
  if (std::isfinite(step_dps) && step_dps > 0.0) yaw_step_dps_ = step_dps;
}

void PilotRateStepper::setLimits(double max_linear_mps, double max_yaw_rate_dps) {
  if (std::isfinite(max_linear_mps) && max_linear_mps > 0.0) max_linear_mps_ = max_linear_mps;
  if (std::isfinite(max_yaw_rate_dps) && max_yaw_rate_dps > 0.0) max_yaw_rate_dps_ = max_yaw_rate_dps;
  setRates(rates_);
}

std::vector<std::pair<std::string, double>> PilotRateStepper::changedParameters(const PilotRates& before) const {
  std::vector<std::pair<std::string, double>> changed;
  if (rates_.surge_mps != before.surge_mps) changed.emplace_back(kSurgeParameter, rates_.surge_mps);
  if (rates_.sway_mps != before.sway_mps) changed.emplace_back(kSwayParameter, rates_.sway_mps);
  if (rates_.heave_mps != before.heave_mps) changed.emplace_back(kHeaveParameter, rates_.heave_mps);
  if (rates_.yaw_rate_dps != before.yaw_rate_dps) changed.emplace_back(kYawRateParameter, rates_.yaw_rate_dps);
  return changed;
}

}  // namespace docksight::core
