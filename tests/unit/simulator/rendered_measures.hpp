#pragma once
// Measurements on rendered pixels, used by the calibration tests: they look only at the image
// (and at where the truth says the LEDs are), never at the renderer's internals.
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "docksight/simulator/simulator.hpp"

namespace docksight::simtest {

// Mean of the 3x3 pixels around `pixel` minus the mean of a ring (radii inner..outer px)
// around `ring_centre`, over the ring's standard deviation (at least half a grey level).
double standOut(const cv::Mat& image, const Eigen::Vector2d& pixel, const Eigen::Vector2d& ring_centre,
                double inner_px, double outer_px);

// The smallest stand-out of the visible LEDs, against a ring outside the whole LED cluster.
double weakestLedStandOut(const core::Frame& frame);

// Intensity-weighted centroid and covariance (px, px^2) of a blob: the pixels of the
// (2 half + 1)^2 window around `centre`, less `background`.
struct BlobMoments final {
  double total = 0.0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
};
BlobMoments blobMoments(const cv::Mat& image, const Eigen::Vector2d& centre, int half, double background = 0.0);

// Exposures 1 us .. 2 s in factors of sqrt(2).
std::vector<double> exposureLadder_us();

// Largest connected blob with pixels at or above `threshold_fraction` of full scale that
// holds a truth-visible LED's pixel (px); 0 when none does.
double ledBlobArea(const core::Frame& frame, double threshold_fraction);

// True when two truth-visible LEDs both stand out (>= min_stand_out) and the 3x3-smoothed
// profile between them dips at least `min_dip` below the lower of the two peaks.
bool twoLedsResolved(const core::Frame& frame, double min_stand_out, double min_dip);

}  // namespace docksight::simtest
