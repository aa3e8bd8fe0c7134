#pragma once
// The whole watt-lsq solve of one frame, as the plugin runs it:
//  - fewer than three LEDs: homing (bearing and elevation of the homing LED);
//  - three LEDs: every P3P solution, each polished by Annex A's Newton iteration, the one
//    nearest the prior chosen and the frame flagged ambiguous when another is about as near;
//  - four or more: Annex A's Newton iteration from the prior; on a cold start (no prior, or the
//    prior's solution does not fit), from the best of the P3P solutions of every group of three
//    LEDs scored by the misfit of all LEDs (closed-form, so no frame depends on a lucky guess);
//  - then, optionally, the maximum-likelihood refinement, and the acceptance checks.
#include <string>

#include "docksight/interfaces/pose_solver.hpp"
#include "docksight/pose/pose_refinement.hpp"
#include "docksight/pose/watt_lsq_solver.hpp"
#include "docksight/pose_solution.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

// Filled from the watt-lsq plugin's parameters (its metadata.json declares each one).
struct WattLsqPoseOptions final {
  WattLsqOptions lsq;
  bool refine{};
  RefinementOptions refinement;
  double max_reprojection_rms_px{};
  double ambiguity_ratio{};
  std::string homing_led_id;  // empty: the UUV model's homing LED
  std::string solver_id;      // names the solver in its solutions and messages
};

// Error status for malformed input (no camera, unknown LED, NaN pixel, no LED at all); a
// solution with valid = false and the reason for degenerate geometry or no fit.
Result<PoseSolution> solveWattLsqPose(const SolverInput& input, const WattLsqPoseOptions& options);

// Closed-form candidate poses for a cold start: the P3P solutions of every group of three
// LEDs (at most `max_groups` groups), sorted by the paraxial misfit of all LEDs, best first.
std::vector<Pose> coldStartCandidates(const PoseObservations& observations, const CameraModel& camera,
                                      std::size_t max_groups = 20);

}  // namespace docksight::core
