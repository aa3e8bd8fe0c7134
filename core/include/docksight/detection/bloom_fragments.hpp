#pragma once
// Bloom fragments. A CCD drains the charge of an over-exposed pixel along its column, so a
// bright LED draws a saturated streak up and down from its core; a detector's erosion cuts that
// streak into blobs of their own, each as saturated, as certain and as round as an LED (near the
// dock the nose LED's streak gave six such blobs, and one was identified as the nose). A
// saturated detection joined to a larger saturated one by an unbroken saturated run of its
// column, a streak no wider than the source's core, is such a fragment. A real LED in line with
// the streak but apart from it (dark pixels between), or joined to it across a saturated
// surface wider than the core (a lit dock interior), is kept.
#include <cstddef>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "docksight/detection.hpp"

namespace docksight::core {

// A pixel counts as saturated at this fraction of full scale (the camera's analogue low-pass
// takes a little off a streak a few pixels wide).
inline constexpr double kBloomSaturatedFraction = 0.9;

// Removes the fragments from `detections` (order kept) and returns how many. `image` is the
// frame the detections came from (CV_8UC1, CV_16UC1, CV_8UC3 or CV_16UC3: a colour pixel is
// saturated when any channel is); `full_scale` its largest value.
std::size_t dropBloomFragments(std::vector<Detection>& detections, const cv::Mat& image, double full_scale);

}  // namespace docksight::core
