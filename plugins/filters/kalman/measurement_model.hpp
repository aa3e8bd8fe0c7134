#pragma once
// A solver's pose as the filter's measurement: the pose itself and its covariance in the
// filter's (position, rotation error) parameterisation. The solver's 6x6 covariance over
// (xi, mu, nu, roll, pitch, yaw) is carried over through the Euler-rate Jacobian
// (euler_covariance.hpp) when it is given and usable; otherwise the declared fallback sigmas
// stand in, isotropic in position and in rotation.
#include <optional>

#include "constant_velocity_model.hpp"
#include "docksight/pose_solution.hpp"

namespace docksight::plugins::kalman {

struct MeasurementNoiseOptions final {
  bool use_solver_covariance = true;
  double covariance_scale = 1.0;   // multiplies the solver's covariance
  bool use_learned_pixel_noise = true;  // and so does the solution's pixel_noise_factor
  double position_sigma_m = 0.0;   // fallback, per axis
  double angle_sigma_rad = 0.0;    // fallback, per rotation axis
};

// None when the solution carries no full 6-DOF pose (invalid, homing only, not finite).
std::optional<PoseMeasurement> poseMeasurementOf(const core::PoseSolution& solution,
                                                 const MeasurementNoiseOptions& options);

}  // namespace docksight::plugins::kalman
