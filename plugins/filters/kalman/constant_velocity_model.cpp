#include "constant_velocity_model.hpp"

#include <array>
#include <cmath>

#include <Eigen/Cholesky>

#include "so3.hpp"

namespace docksight::plugins::kalman {

namespace {

// The error-state elements a pose measurement observes: position and attitude.
constexpr std::array<int, 6> kObserved{kPosition, kPosition + 1, kPosition + 2, kAttitude, kAttitude + 1, kAttitude + 2};

// White acceleration of density q over dt, per axis: the discrete covariance of the
// (integral, rate) pair is q [dt^3/3, dt^2/2; dt^2/2, dt].
void addWhiteAcceleration(Matrix12d& covariance, int value, int rate, double density, double dt_s) {
  const double dt2 = dt_s * dt_s;
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  covariance.block<3, 3>(value, value) += (density * dt2 * dt_s / 3.0) * identity;
  covariance.block<3, 3>(value, rate) += (density * dt2 / 2.0) * identity;
  covariance.block<3, 3>(rate, value) += (density * dt2 / 2.0) * identity;
  covariance.block<3, 3>(rate, rate) += (density * dt_s) * identity;
}

}  // namespace

void predict(PoseState& state, double dt_s, const ProcessNoise& noise) {
  if (!(dt_s > 0.0)) return;
  const Eigen::Vector3d turn = state.angular_velocity_rps * dt_s;
  const Eigen::Quaterniond step = expMap(turn);

  // Error dynamics to first order: dp' = dp + dt dv; and with A' = Exp(w dt) A,
  // dtheta' = Exp(w dt) dtheta + J_l(w dt) dt domega (the adjoint of SO(3) is the rotation).
  Matrix12d f = Matrix12d::Identity();
  f.block<3, 3>(kPosition, kVelocity) = dt_s * Eigen::Matrix3d::Identity();
  f.block<3, 3>(kAttitude, kAttitude) = step.toRotationMatrix();
  f.block<3, 3>(kAttitude, kAngularVelocity) = dt_s * leftJacobian(turn);

  state.position_m += state.velocity_mps * dt_s;
  state.orientation = (step * state.orientation).normalized();
  state.covariance = f * state.covariance * f.transpose();
  addWhiteAcceleration(state.covariance, kPosition, kVelocity, noise.acceleration_m2ps3, dt_s);
  addWhiteAcceleration(state.covariance, kAttitude, kAngularVelocity, noise.angular_acceleration_rad2ps3, dt_s);
}

Innovation innovationOf(const PoseState& state, const PoseMeasurement& measurement) {
  Innovation innovation;
  innovation.residual.head<3>() = measurement.position_m - state.position_m;
  // The rotation that takes the prediction to the measurement, A_m = Exp(r) A_hat: the shortest
  // one, so a yaw of 179 deg against -179 deg is a 2 deg residual.
  innovation.residual.tail<3>() = logMap(measurement.orientation * state.orientation.conjugate());
  core::Matrix6d s;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) s(i, j) = state.covariance(kObserved[i], kObserved[j]);
  s += measurement.covariance;
  innovation.covariance = 0.5 * (s + s.transpose());
  const Eigen::LLT<core::Matrix6d> llt(innovation.covariance);
  if (llt.info() != Eigen::Success) return innovation;
  innovation.covariance_inverse = llt.solve(core::Matrix6d::Identity());
  innovation.nis = innovation.residual.dot(innovation.covariance_inverse * innovation.residual);
  innovation.valid = std::isfinite(innovation.nis);
  return innovation;
}

void correct(PoseState& state, const Innovation& innovation, const PoseMeasurement& measurement) {
  if (!innovation.valid) return;
  // P H^T: the observed columns of P.
  Eigen::Matrix<double, 12, 6> pht;
  for (int j = 0; j < 6; ++j) pht.col(j) = state.covariance.col(kObserved[j]);
  const Eigen::Matrix<double, 12, 6> gain = pht * innovation.covariance_inverse;
  const Vector12d dx = gain * innovation.residual;

  Matrix12d i_kh = Matrix12d::Identity();
  for (int j = 0; j < 6; ++j) i_kh.col(kObserved[j]) -= gain.col(j);
  Matrix12d p = i_kh * state.covariance * i_kh.transpose() + gain * measurement.covariance * gain.transpose();

  const Eigen::Vector3d dtheta = dx.segment<3>(kAttitude);
  state.position_m += dx.segment<3>(kPosition);
  state.velocity_mps += dx.segment<3>(kVelocity);
  state.orientation = (expMap(dtheta) * state.orientation).normalized();
  state.angular_velocity_rps += dx.segment<3>(kAngularVelocity);

  // The error is now measured from the corrected orientation: with A = Exp(e) A_hat and
  // A_hat' = Exp(dtheta) A_hat, e' = e - dtheta + [dtheta/2]x e to first order, so the attitude
  // rows and columns of P turn by G = I + [dtheta/2]x.
  const Eigen::Matrix3d g = Eigen::Matrix3d::Identity() + 0.5 * skew(dtheta);
  p.middleRows<3>(kAttitude) = (g * p.middleRows<3>(kAttitude)).eval();
  p.middleCols<3>(kAttitude) = (p.middleCols<3>(kAttitude) * g.transpose()).eval();
  state.covariance = 0.5 * (p + p.transpose());
}

}  // namespace docksight::plugins::kalman
