#pragma once
// The two fits behind calibrateCheckerboard, each in its own file.
#include <vector>

#include "docksight/calibration/checkerboard_calibration.hpp"

namespace docksight::core::calibration {

// OpenCV's axes (x right, y down, z forward) to DockSight's camera axes (xi forward, mu right,
// nu down).
Eigen::Matrix3d openCvToCameraAxes();

// cv::calibrateCamera: focal (fx = fy when `equal_focal`), principal point, k1 k2 p1 p2 k3.
Result<CameraFit> fitPinhole(const std::vector<CheckerboardView>& views, const CheckerboardPattern& pattern,
                             int width_px, int height_px, bool equal_focal);

// The flat-port model by Levenberg-Marquardt from the pinhole fit's focal, principal point and
// poses; the water index held at `water_index`.
Result<CameraFit> fitRefractive(const std::vector<CheckerboardView>& views, const CheckerboardPattern& pattern,
                                const CameraFit& start, double water_index, bool equal_focal);

}  // namespace docksight::core::calibration
