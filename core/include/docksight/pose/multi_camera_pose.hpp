#pragma once
// The whole multi-camera solve of one instant, as the multi-camera plugin runs it:
//  - every camera's identified LEDs are checked as a single-camera solver checks them;
//  - at least three sightings in all, of at least three different, non-collinear LEDs (two
//    LEDs in one camera and a third in another is enough: six equations for six unknowns;
//    one LED seen twice adds equations but not the third point a rotation needs);
//  - the Annex B least squares (MultiCameraLsq) from the prior; on a cold start, or when the
//    prior's solution does not fit, from the closed-form P3P poses of every camera with three
//    or more LEDs and, when no camera has three, from a coarse set of attitudes;
//  - exactly three sightings: every distinct fitting solution is kept and the one nearest the
//    prior chosen, flagged ambiguous as the single-camera solver does;
//  - then, optionally, the maximum-likelihood refinement over all cameras (each camera's own
//    distortion and refraction) with its covariance, and the acceptance checks.
#include <string>

#include "docksight/interfaces/pose_solver.hpp"
#include "docksight/pose/pose_refinement.hpp"
#include "docksight/pose/watt_lsq_solver.hpp"
#include "docksight/pose_solution.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

// Filled from the multi-camera plugin's parameters (its metadata.json declares each one).
struct MultiCameraPoseOptions final {
  WattLsqOptions lsq;
  bool refine{};
  RefinementOptions refinement;
  double max_reprojection_rms_px{};
  double ambiguity_ratio{};
  std::string solver_id;  // names the solver in its solutions and messages
};

// Error status for malformed input (no UUV model, no camera, a bad camera model, unknown LED,
// NaN pixel, non-finite mount); a solution with valid = false and the reason for too few
// sightings, degenerate geometry or no fit.
Result<PoseSolution> solveMultiCameraPose(const MultiCameraSolverInput& input, const MultiCameraPoseOptions& options);

}  // namespace docksight::core
