#pragma once
// The checks every solver applies before calling a pose valid: finite, every LED in front of
// the camera, and a reprojection misfit no larger than the noise allows. Also fills the
// reprojection RMS and, when the solver has none, the covariance from the Jacobian.
#include <span>

#include "docksight/camera_model.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "docksight/pose/rig_view.hpp"
#include "docksight/pose_solution.hpp"

namespace docksight::core {

enum class MisfitModel {
  Full = 1,   // the camera's projection (distortion, refraction): for pixel-space solvers
  Paraxial,   // C times the (P, Q) misfit: for solvers that fit CameraModel::normalised
};

// Sets solution.valid (true only when every check passes) and explains a rejection in
// solution.message. `max_rms_px` gates the misfit in `model`.
void acceptSolution(PoseSolution& solution, const CameraModel& camera, const PoseObservations& observations,
                    MisfitModel model, double max_rms_px);

// The same for a common-frame pose over every camera of a rig (each LED in front of the camera
// that saw it, the misfit over all sightings).
void acceptRigSolution(PoseSolution& solution, std::span<const RigView> views, MisfitModel model, double max_rms_px);

}  // namespace docksight::core
