#include "ewma_filter.hpp"

#include <limits>

#include "plugin_metadata.hpp"

namespace docksight::plugins::ewma {

namespace {

double seconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

bool fullPose(const core::PoseSolution& solution) {
  return solution.valid && !solution.homing_only && solution.pose.isFinite();
}

}  // namespace

const core::ParameterBinder<EwmaSettings>& ewmaParameterBinder() {
  static const core::ParameterBinder<EwmaSettings> binder(
      core::schemaFromMetadataJson(kMetadataJson),
      {{"alpha", &EwmaSettings::alpha}, {"max_hold_s", &EwmaSettings::max_hold_s}});
  return binder;
}

EwmaPoseFilter::EwmaPoseFilter() : settings_(ewmaParameterBinder().defaults()) {}

core::Status EwmaPoseFilter::setParameters(const core::ParameterSet& parameters) {
  auto next = ewmaParameterBinder().apply(parameters, settings_);
  if (!next) return core::Status::error(std::string(kPluginId) + ": " + next.error());
  // The schema's range is closed; an average that never moves is not a filter.
  if (!(next->alpha > 0.0)) return core::Status::error(std::string(kPluginId) + ": alpha must be above 0");
  settings_ = std::move(next).value();
  return core::Status::ok();
}

void EwmaPoseFilter::reset() {
  average_.reset();
  last_update_ns_ = 0;
  last_measured_ns_ = 0;
}

void EwmaPoseFilter::blend(const core::PoseSolution& measurement) {
  const double alpha = settings_.alpha;
  const Eigen::Quaterniond measured = measurement.pose.quaternion();
  // The steady-state variance of an EWMA of independent poses is alpha / (2 - alpha) of theirs.
  const double variance_ratio = alpha / (2.0 - alpha);
  if (!average_ || alpha == 1.0) {
    // Nothing to average with, or nothing kept: the measurement as it came, angles and all,
    // not round-tripped through a quaternion.
    Average fresh;
    fresh.position_m = measurement.pose.position_m;
    fresh.orientation = measured;
    fresh.pose = measurement.pose;
    if (measurement.covariance) fresh.covariance = *measurement.covariance;
    average_ = fresh;
    return;
  }
  // (1 - alpha) p + alpha m rather than p + alpha (m - p): exact at the ends.
  average_->position_m = (1.0 - alpha) * average_->position_m + alpha * measurement.pose.position_m;
  // Eigen's slerp takes the shorter arc (it flips a quaternion on the far hemisphere), so
  // q and -q, the same rotation, blend alike.
  average_->orientation = average_->orientation.slerp(alpha, measured).normalized();
  average_->pose = core::Pose::fromQuaternion(average_->orientation, average_->position_m);
  average_->covariance.reset();
  if (measurement.covariance) average_->covariance = variance_ratio * *measurement.covariance;
}

core::PoseEstimate EwmaPoseFilter::update(std::int64_t timestamp_ns,
                                          const std::optional<core::PoseSolution>& measurement) {
  // Time that runs back (a replay started over) means the average belongs to another run.
  if (average_ && timestamp_ns < last_update_ns_) reset();
  last_update_ns_ = timestamp_ns;
  if (measurement && fullPose(*measurement)) {
    // Held too long: the average describes a pose the target has left.
    if (average_ && seconds(timestamp_ns - last_measured_ns_) > settings_.max_hold_s) average_.reset();
    blend(*measurement);
    last_measured_ns_ = timestamp_ns;
  }

  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  core::PoseEstimate estimate;
  estimate.timestamp_ns = timestamp_ns;
  // No model of motion: no velocity, and no covariance unless the solver gave one.
  estimate.velocity.setConstant(kNan);
  estimate.covariance.setConstant(kNan);
  if (!average_) return estimate;
  estimate.valid = seconds(timestamp_ns - last_measured_ns_) <= settings_.max_hold_s;
  estimate.pose = average_->pose;
  if (average_->covariance) estimate.covariance = *average_->covariance;
  return estimate;
}

}  // namespace docksight::plugins::ewma
