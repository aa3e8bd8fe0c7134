#include "kalman_filter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "chi_square.hpp"
#include "docksight/units.hpp"
#include "euler_covariance.hpp"
#include "plugin_metadata.hpp"

namespace docksight::plugins::kalman {

namespace {

// A pose has six degrees of freedom: the NIS of a consistent filter is chi-square(6), mean 6.
constexpr int kPoseDof = 6;
constexpr std::array<int, 6> kPoseElements{kPosition, kPosition + 1, kPosition + 2, kAttitude, kAttitude + 1, kAttitude + 2};

double seconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

}  // namespace

const core::ParameterBinder<KalmanSettings>& kalmanParameterBinder() {
  using S = KalmanSettings;
  static const core::ParameterBinder<S> binder(
      core::schemaFromMetadataJson(kMetadataJson),
      {{"acceleration_noise_mps2", &S::acceleration_noise_mps2},
       {"angular_acceleration_noise_dps2", &S::angular_acceleration_noise_dps2},
       {"use_solver_covariance", &S::use_solver_covariance},
       {"covariance_scale", &S::covariance_scale},
       {"use_learned_pixel_noise", &S::use_learned_pixel_noise},
       {"position_sigma_m", &S::position_sigma_m},
       {"angle_sigma_deg", &S::angle_sigma_deg},
       {"gate_probability", &S::gate_probability},
       {"max_consecutive_rejections", &S::max_consecutive_rejections},
       {"max_coast_s", &S::max_coast_s},
       {"initial_velocity_sigma_mps", &S::initial_velocity_sigma_mps},
       {"initial_angular_velocity_sigma_dps", &S::initial_angular_velocity_sigma_dps},
       {"adaptive_noise", &S::adaptive_noise},
       {"adaptive_memory_frames", &S::adaptive_memory_frames},
       {"adaptive_max_scale", &S::adaptive_max_scale}});
  return binder;
}

KalmanPoseFilter::KalmanPoseFilter() : settings_(kalmanParameterBinder().defaults()) {
  // The values derived from the settings (the gate, the noise options) follow from the same
  // path as any later change; the schema's defaults always pass it.
  (void)setParameters(core::ParameterSet{});
}

core::Status KalmanPoseFilter::setParameters(const core::ParameterSet& parameters) {
  auto next = kalmanParameterBinder().apply(parameters, settings_);
  if (!next) return core::Status::error(std::string(kPluginId) + ": " + next.error());
  const auto gate = chiSquareQuantile(next->gate_probability, kPoseDof);
  if (!gate) return core::Status::error(std::string(kPluginId) + ": gate_probability has no chi-square quantile");
  settings_ = std::move(next).value();
  gate_nis_ = *gate;
  noise_options_.use_solver_covariance = settings_.use_solver_covariance;
  noise_options_.covariance_scale = settings_.covariance_scale;
  noise_options_.use_learned_pixel_noise = settings_.use_learned_pixel_noise;
  noise_options_.position_sigma_m = settings_.position_sigma_m;
  noise_options_.angle_sigma_rad = core::degToRad(settings_.angle_sigma_deg);
  adapter_ = ProcessNoiseAdapter(settings_.adaptive_memory_frames, settings_.adaptive_max_scale);
  return core::Status::ok();
}

void KalmanPoseFilter::reset() {
  state_.reset();
  last_update_ns_ = 0;
  last_accepted_ns_ = 0;
  consecutive_rejections_ = 0;
  rejected_total_ = 0;
  restarts_ = 0;
  adapter_.clear();
  last_rejected_ = false;
  last_compared_ = false;
  last_nis_ = 0.0;
}

core::PoseEstimate KalmanPoseFilter::update(std::int64_t timestamp_ns,
                                            const std::optional<core::PoseSolution>& solution) {
  last_rejected_ = false;
  last_compared_ = false;
  std::optional<PoseMeasurement> measurement;
  if (solution) measurement = poseMeasurementOf(*solution, noise_options_);
  // Time that runs back (a replay started over) means the history belongs to another run.
  if (state_ && timestamp_ns < last_update_ns_) reset();
  if (!state_) {
    // An ambiguous pose may be the wrong one of two: the filter would then gate out the right
    // poses that follow until it restarts. It waits for one the solver is sure of.
    if (measurement && !measurement->ambiguous) start(timestamp_ns, *measurement);
    return estimateAt(timestamp_ns);
  }

  predict(*state_, seconds(timestamp_ns - last_update_ns_), processNoise());
  last_update_ns_ = timestamp_ns;
  if (!measurement) return estimateAt(timestamp_ns);

  // Coasted past max_coast_s: the prediction is too old to judge a pose by; start over.
  if (seconds(timestamp_ns - last_accepted_ns_) > settings_.max_coast_s) {
    if (measurement->ambiguous) return estimateAt(timestamp_ns);  // not one to start from
    adapter_.clear();
    start(timestamp_ns, *measurement);
    return estimateAt(timestamp_ns);
  }
  const Innovation innovation = innovationOf(*state_, *measurement);
  if (!innovation.valid) {
    // A covariance that is no longer positive definite: nothing left to gate against.
    if (measurement->ambiguous) return estimateAt(timestamp_ns);
    ++restarts_;
    start(timestamp_ns, *measurement);
    return estimateAt(timestamp_ns);
  }
  last_compared_ = true;
  last_nis_ = innovation.nis;
  if (innovation.nis <= gate_nis_) {
    if (settings_.adaptive_noise) adapter_.observe(innovation, measurement->covariance);
    correct(*state_, innovation, *measurement);
    last_accepted_ns_ = timestamp_ns;
    consecutive_rejections_ = 0;
  } else if (consecutive_rejections_ >= settings_.max_consecutive_rejections && !measurement->ambiguous) {
    // One pose more than the allowed run of rejections disagrees with the prediction: the
    // target is where the poses say, not where the filter thought.
    ++restarts_;
    start(timestamp_ns, *measurement, true);
  } else {
    ++consecutive_rejections_;
    ++rejected_total_;
    last_rejected_ = true;
    // A manoeuvre the noise does not allow is rejected too: it still counts, though only as
    // much as a pose at the gate.
    if (settings_.adaptive_noise) adapter_.observe(innovation, measurement->covariance, gate_nis_ / innovation.nis);
  }
  return estimateAt(timestamp_ns);
}

void KalmanPoseFilter::start(std::int64_t timestamp_ns, const PoseMeasurement& measurement, bool keep_motion) {
  PoseState state;
  if (keep_motion && state_) {
    state.velocity_mps = state_->velocity_mps;
    state.angular_velocity_rps = state_->angular_velocity_rps;
  }
  state.position_m = measurement.position_m;
  state.orientation = measurement.orientation;
  state.covariance = Matrix12d::Zero();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) state.covariance(kPoseElements[i], kPoseElements[j]) = measurement.covariance(i, j);
  const double v = settings_.initial_velocity_sigma_mps;
  const double w = core::degToRad(settings_.initial_angular_velocity_sigma_dps);
  state.covariance.block<3, 3>(kVelocity, kVelocity) = v * v * Eigen::Matrix3d::Identity();
  state.covariance.block<3, 3>(kAngularVelocity, kAngularVelocity) = w * w * Eigen::Matrix3d::Identity();
  state_ = state;
  last_update_ns_ = timestamp_ns;
  last_accepted_ns_ = timestamp_ns;
  consecutive_rejections_ = 0;
}

double KalmanPoseFilter::positionNoiseScale() const {
  return settings_.adaptive_noise ? adapter_.positionScale() : 1.0;
}

double KalmanPoseFilter::attitudeNoiseScale() const {
  return settings_.adaptive_noise ? adapter_.attitudeScale() : 1.0;
}

ProcessNoise KalmanPoseFilter::processNoise() const {
  const double a = settings_.acceleration_noise_mps2;
  const double alpha = core::degToRad(settings_.angular_acceleration_noise_dps2);
  return {positionNoiseScale() * a * a, attitudeNoiseScale() * alpha * alpha};
}

core::PoseEstimate KalmanPoseFilter::estimateAt(std::int64_t timestamp_ns) const {
  core::PoseEstimate estimate;
  estimate.timestamp_ns = timestamp_ns;
  estimate.measurement_rejected = last_rejected_;
  estimate.innovation_nis = last_compared_ ? last_nis_ : std::numeric_limits<double>::quiet_NaN();
  if (!state_) return estimate;
  estimate.valid = seconds(timestamp_ns - last_accepted_ns_) <= settings_.max_coast_s;
  estimate.pose = core::Pose::fromQuaternion(state_->orientation, state_->position_m);

  core::Matrix6d pose_covariance;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) pose_covariance(i, j) = state_->covariance(kPoseElements[i], kPoseElements[j]);
  if (auto euler = rotationErrorToEulerCovariance(pose_covariance, estimate.pose)) {
    estimate.covariance = *euler;
  } else {
    // At gimbal lock roll and yaw are not separately defined: their variances are unbounded.
    estimate.covariance = core::Matrix6d::Zero();
    estimate.covariance.topLeftCorner<3, 3>() = pose_covariance.topLeftCorner<3, 3>();
    estimate.covariance.bottomRightCorner<3, 3>().diagonal().setConstant(std::numeric_limits<double>::infinity());
  }
  estimate.velocity.head<3>() = state_->velocity_mps;
  if (auto inverse = inverseEulerRateMatrix(estimate.pose)) estimate.velocity.tail<3>() = *inverse * state_->angular_velocity_rps;
  else estimate.velocity.tail<3>().setConstant(std::numeric_limits<double>::quiet_NaN());
  return estimate;
}

}  // namespace docksight::plugins::kalman
