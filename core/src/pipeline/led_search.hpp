#pragma once
// Active search: where a pose puts the UUV's LEDs in the image. The tracker relaxes its
// certainty and persistence rules there, and the detectors are given windows there, so that an
// LED the exposure leaves dim, or one coming back from behind the hull, rejoins the pose at
// once instead of after the full persistence wait.
#include <vector>

#include <opencv2/core/types.hpp>

#include "docksight/camera_model.hpp"
#include "docksight/pose.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

// The pixels of the model LEDs `pose` says are clearly visible: in front of the camera, at least
// `image_margin_px` inside the image and with a line of sight that clears the hull by
// `hull_margin_m`. LEDs near the silhouette or the border are left out, since only part of
// their glow may show and a search there would take the glow's centroid for the LED's.
std::vector<cv::Point2d> expectedLedPixels(const Pose& pose, const UuvModel& uuv, const CameraModel& camera,
                                           double hull_margin_m, double image_margin_px);

}  // namespace docksight::core
