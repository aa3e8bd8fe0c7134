#pragma once
// Rotations as the filter perturbs them: R = Exp(dtheta) R_hat, a small rotation dtheta
// (radians, camera axes) applied on the left of the estimate. A 3-vector error has no wrap
// and no singularity, unlike Euler angles, whose yaw jumps at +-180 deg for a nose-on UUV.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace docksight::plugins::kalman {

// The rotation by angle |phi| about phi / |phi|.
Eigen::Quaterniond expMap(const Eigen::Vector3d& phi_rad);
// Its inverse: the rotation vector of `q`, of angle at most pi.
Eigen::Vector3d logMap(const Eigen::Quaterniond& q);
// The skew matrix [v]x, with [v]x w = v x w.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);
// The left Jacobian of SO(3): Exp(phi + d) ~ Exp(J_l(phi) d) Exp(phi) for small d.
Eigen::Matrix3d leftJacobian(const Eigen::Vector3d& phi_rad);

}  // namespace docksight::plugins::kalman
