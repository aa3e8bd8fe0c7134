#pragma once
// The "kalman" pose filter: the model of constant_velocity_model.hpp run over the frames, with
// the decisions around it. A pose whose normalised innovation squared (NIS) exceeds the gate
// is rejected and only predicted through; after max_consecutive_rejections in a row the filter
// restarts from the newest pose. Without a pose it coasts, valid for max_coast_s. A pose the
// solver flags ambiguous updates the filter when it passes the gate but never starts or
// restarts it. Options are bound to the schema of metadata.json.
#include <cstdint>
#include <optional>

#include "adaptive_noise.hpp"
#include "constant_velocity_model.hpp"
#include "docksight/interfaces/pose_filter.hpp"
#include "docksight/parameter_binding.hpp"
#include "measurement_model.hpp"

namespace docksight::plugins::kalman {

// Each member is a parameter of metadata.json, in its units.
struct KalmanSettings final {
  double acceleration_noise_mps2{};
  double angular_acceleration_noise_dps2{};
  bool use_solver_covariance{};
  double covariance_scale{};
  bool use_learned_pixel_noise{};
  double position_sigma_m{};
  double angle_sigma_deg{};
  double gate_probability{};
  int max_consecutive_rejections{};
  double max_coast_s{};
  double initial_velocity_sigma_mps{};
  double initial_angular_velocity_sigma_dps{};
  bool adaptive_noise{};
  int adaptive_memory_frames{};
  double adaptive_max_scale{};
};

const core::ParameterBinder<KalmanSettings>& kalmanParameterBinder();

class KalmanPoseFilter final : public core::PoseFilter {
 public:
  KalmanPoseFilter();

  core::Status setParameters(const core::ParameterSet& parameters) override;
  core::PoseEstimate update(std::int64_t timestamp_ns, const std::optional<core::PoseSolution>& measurement) override;
  void reset() override;

  const KalmanSettings& settings() const { return settings_; }
  double gateThreshold() const { return gate_nis_; }
  // Since the last reset(): poses rejected by the gate, and restarts after too many in a row.
  long long rejectedCount() const { return rejected_total_; }
  long long restartCount() const { return restarts_; }
  // The factors the adaptive process noise is at, for position and for attitude (1 without
  // adaptive_noise).
  double positionNoiseScale() const;
  double attitudeNoiseScale() const;
  // The state after the last update; none before the first pose.
  const std::optional<PoseState>& state() const { return state_; }

 private:
  // The filter from `measurement` alone; with `keep_motion` the velocities it had are kept as
  // the (uncertain) guess, since a jump in position says nothing about them.
  void start(std::int64_t timestamp_ns, const PoseMeasurement& measurement, bool keep_motion = false);
  ProcessNoise processNoise() const;
  core::PoseEstimate estimateAt(std::int64_t timestamp_ns) const;

  KalmanSettings settings_;
  MeasurementNoiseOptions noise_options_;
  double gate_nis_ = 0.0;

  std::optional<PoseState> state_;
  std::int64_t last_update_ns_ = 0;
  std::int64_t last_accepted_ns_ = 0;
  int consecutive_rejections_ = 0;
  long long rejected_total_ = 0;
  long long restarts_ = 0;
  ProcessNoiseAdapter adapter_;
  bool last_rejected_ = false;
  double last_nis_ = 0.0;
  bool last_compared_ = false;
};

}  // namespace docksight::plugins::kalman
