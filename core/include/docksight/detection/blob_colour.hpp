#pragma once
// A blob's colour on a colour frame: the mean linear B, G, R the light adds over the blob, with
// the water's and the scene's background around it taken off. An LED imaged as a saturated
// core reads white whatever its colour, so only pixels short of full scale in every channel
// count (its glow, the core's rim); a blob saturated throughout has no colour to measure.
#include <optional>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/matx.hpp>

#include "docksight/detection.hpp"

namespace docksight::core {

struct BlobColour final {
  cv::Vec3d mean_bgr;    // background-subtracted mean over the pixels used, raw pixel units
  int pixels = 0;        // unsaturated pixels inside the blob's disc that were used
};

// The colour of `detection` on `image` (CV_8UC3 or CV_16UC3, B, G, R, linear, `full_scale` its
// largest value: Frame::fullScale); empty for a
// mono image, a blob outside the image, or one with fewer than three unsaturated pixels or no
// light above its background. The blob's disc has the radius of its area (or its glow, if
// larger); the background is the median per channel of a ring a few pixels outside it.
std::optional<BlobColour> measureBlobColour(const cv::Mat& image, const Detection& detection, double full_scale);

}  // namespace docksight::core
