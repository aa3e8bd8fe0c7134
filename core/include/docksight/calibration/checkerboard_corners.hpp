#pragma once
// Finding a checkerboard's inner corners in one frame: OpenCV's chessboard finder on an 8-bit
// copy, then each corner refined to a fraction of a pixel (cv::cornerSubPix on the frame's full
// depth). Corners come in the finder's order, row by row; for a board that looks the same
// turned half round the finder may start from either end, which a calibration does not mind
// (the other order is the same board turned about its centre).
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "docksight/calibration/checkerboard_pattern.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

// Empty (no error) when the frame holds no board of this pattern. Fails on an image type no
// camera gives (not mono8, mono16 or bgr8) or significant bits outside 1..16.
Result<std::optional<std::vector<Eigen::Vector2d>>> findCheckerboardCorners(const cv::Mat& image, int significant_bits,
                                                                            const CheckerboardPattern& pattern);

}  // namespace docksight::core
