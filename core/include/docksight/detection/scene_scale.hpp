#pragma once
// Detector and fusion sizes are stated in pixels of the default camera (696 x 520, focal
// length 956 px). An LED at a given range images larger in proportion to the focal length in
// pixels, so a camera with another focal length or resolution scales those sizes by the ratio
// of focal lengths: lengths by it, areas by its square. At the default camera nothing changes.
#include "docksight/camera_model.hpp"

namespace docksight::core {

// The focal length, in pixels, at which pixel-valued detection parameters are stated.
inline constexpr double kReferenceFocalLength_px = 956.0;

// Focal length of `camera` (mean of fx and fy) over the reference; 1 without a camera.
double sceneScale(const CameraModel* camera);

// A length in reference pixels at this scale, rounded (an odd length to the nearest odd one),
// at least `minimum`.
int scaledLength_px(int reference_px, double scale, int minimum = 1);
// An area in reference pixels at this scale.
double scaledArea_px(double reference_px, double scale);

}  // namespace docksight::core
