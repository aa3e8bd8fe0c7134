#pragma once
// The pose covariance the believed model's own uncertainty adds. A calibration states how well
// it knows the camera (camera.json "uncertainty") and the LED positions (uuv.json
// "position_sigma_m"); an error in them moves every solution the same way, which the pixel
// noise covariance (the inverse information) does not contain. To first order the solver's
// least squares answers a model error dm with the pose error
//     dpose = -H^-1 J^T W B dm,   H = J^T W J,  B = d residuals / d model,
// so the model adds G S G^T, G = H^-1 J^T W B, S the model's covariance.
#include <vector>

#include "docksight/camera_model.hpp"
#include "docksight/pose.hpp"
#include "docksight/pose_solution.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

// True when the camera or any LED carries a stated uncertainty.
bool hasModelUncertainty(const CameraModel& camera, const UuvModel& uuv);

// The 6 x 6 pose covariance (xi, mu, nu, roll, pitch, yaw) due to the model's stated
// uncertainty for the LEDs seen at `correspondences` with the solution `pose`. Zero when
// nothing is stated; parameters without a stated deviation add nothing. Error when an LED does
// not project or the pose is not observable from these LEDs.
Result<Matrix6d> modelPoseCovariance(const CameraModel& camera, const UuvModel& uuv,
                                     const std::vector<Correspondence>& correspondences, const Pose& pose);

}  // namespace docksight::core
