#pragma once
// Maximum-likelihood pose refinement: Levenberg-Marquardt on the pixel reprojection error
// through the full camera model, each LED weighted by its pixel noise (1 / sigma^2). The
// rotation is updated on SO(3) (A <- exp([w]x) A), so no Euler singularity is crossed; the
// 6 x 6 covariance (xi, mu, nu, roll, pitch, yaw) is the inverse information at the solution.
// Usable after any solver.
#include <optional>
#include <span>
#include <string>

#include "docksight/camera_model.hpp"
#include "docksight/pose.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "docksight/pose/rig_view.hpp"
#include "docksight/pose_solution.hpp"

namespace docksight::core {

struct RefinementOptions final {
  int max_iterations = 30;
  // Converged when |dt| / range + |dw| falls below this (dimensionless; rad for w).
  double step_tolerance = 1e-12;
  // The covariance costs a second Jacobian pass and an eigen-decomposition; a caller that only
  // compares fits (the geometry identifier's hypotheses) leaves it out.
  bool estimate_covariance = true;
};

struct RefinementResult final {
  bool converged = false;
  std::string message;                 // why not converged, or why there is no covariance
  Pose pose;
  std::optional<Matrix6d> covariance;
  int iterations = 0;
  double chi_square = 0.0;             // sum of (residual / sigma)^2
  double rms_px = 0.0;                 // RMS pixel residual
};

RefinementResult refinePose(const CameraModel& camera, const PoseObservations& observations, const Pose& start,
                            const RefinementOptions& options = {});

// The same over several cameras: the common-frame pose that best fits every view's LEDs
// (at least three sightings in all); refinePose is this with the one camera's view at the
// origin.
RefinementResult refineRigPose(std::span<const RigView> views, const Pose& start, const RefinementOptions& options = {});

}  // namespace docksight::core
