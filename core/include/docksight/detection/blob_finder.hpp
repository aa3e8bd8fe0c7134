#pragma once
// The step both detectors share after computing their level image (intensity or gradient):
// binarise (level > threshold, operator mask removed), erode then dilate, 8-connected blobs,
// and per-blob measurements with an intensity-weighted sub-pixel centroid.
//
// The result equals the plain chain threshold -> erode -> dilate ->
// connectedComponentsWithStats on the whole region, but only the parts of the region that can
// hold a pixel surviving the erosion (a vertical run of erode_px pixels above the threshold) are
// processed: with sparse LEDs, a few small windows.
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "docksight/detection/component_labeller.hpp"

namespace docksight::core {

enum class CentroidWeighting {
  AboveThreshold = 1,  // weight = intensity - weight_level (the level image is the intensity)
  AboveBlobMinimum,    // weight = intensity - the blob's smallest intensity
};

struct BlobFinderSettings final {
  int erode_px = 3;          // square kernel width; 1: no erosion
  int dilate_px = 3;         // square kernel width; 1: no dilation
  int min_area_px = 1;       // smaller blobs (after erode/dilate) are dropped
  long long max_area_px = -1; // larger blobs are dropped (negative: no limit)
  double full_scale = 255.0; // intensity at which a pixel counts as saturated
  CentroidWeighting weighting = CentroidWeighting::AboveThreshold;
  double weight_level = 0.0; // for AboveThreshold
  bool keep_pixels = false;  // record each blob's pixels (tests, diagnostics)
};

struct BlobMeasurement final {
  cv::Rect bounding_box;               // image coordinates
  int area_px = 0;
  cv::Point2d centroid_px;             // weighted; pixel centres at integer coordinates
  double mean_intensity = 0.0;
  double peak_intensity = 0.0;
  double saturated_fraction = 0.0;
  double mean_level = 0.0;             // of the level image (= intensity for threshold)
  double peak_level = 0.0;
  // The saturated pixels' own centroid (unweighted; meaningful when saturated_fraction > 0):
  // an LED's core inside its halo.
  cv::Point2d saturated_centroid_px;
  // Second central moments of the blob's pixel positions (unweighted), px^2: its shape.
  double moment_xx_px2 = 0.0, moment_yy_px2 = 0.0, moment_xy_px2 = 0.0;
  std::vector<cv::Point> pixels;       // only with keep_pixels
};

// BlobFinder's first step looks at the region in square tiles of this size, counted from the
// region's top-left corner.
inline constexpr int kBlobTilePx = 16;

// The tiles of `region` (clipped to the image) that can hold a pixel surviving erosion by an
// erode_px square: CV_8UC1, ceil(height / kBlobTilePx) rows by ceil(width / kBlobTilePx)
// columns, 1 where marked, else 0. Every marked tile holds a pixel above the threshold.
// BlobFinder::find processes only these tiles' neighbourhoods; public for tests and
// diagnostics. Empty for an empty region or a level image that is not CV_8UC1 / CV_16UC1.
cv::Mat erosionCandidateTiles(const cv::Mat& level, int threshold, const cv::Rect& region, int erode_px);

class BlobFinder final {
 public:
  // `level`: CV_8UC1 or CV_16UC1, the image thresholded. `intensity`: the image reported and
  // used for the centroid (same size, 8U or 16U; may be `level`). `ignore_mask`: CV_8UC1 of
  // the same size or empty. Only pixels inside `region` are considered; the region's edges act
  // as image edges. Appends to `out`.
  void find(const cv::Mat& level, int threshold, const cv::Mat& intensity,
            const cv::Mat& ignore_mask, const cv::Rect& region,
            const BlobFinderSettings& settings, std::vector<BlobMeasurement>& out);

 private:
  void findActiveTiles(const cv::Mat& level, int threshold, const cv::Rect& region, int run);
  void collectWindows(const cv::Rect& region, int margin);
  void processWindow(const cv::Mat& level, int threshold, const cv::Mat& intensity,
                     const cv::Mat& ignore_mask, const cv::Rect& region, const cv::Rect& inner,
                     const BlobFinderSettings& settings, std::vector<BlobMeasurement>& out);

  // Reused between calls so that a frame allocates (almost) nothing.
  std::vector<unsigned char> tiles_;
  std::vector<std::uint64_t> hot_bits_;     // tiles where the run test may pass (a bit per tile)
  std::vector<std::uint64_t> marked_bits_;  // tiles that can hold an erosion survivor (a bit per tile)
  int tile_columns_ = 0;
  int tile_rows_ = 0;
  std::vector<cv::Rect> windows_;
  std::vector<int> stack_;
  cv::Mat erode_kernel_;
  cv::Mat dilate_kernel_;
  cv::Mat binary_;
  cv::Mat eroded_;
  cv::Mat opened_;
  ComponentLabeller labeller_;  // a window's components, in window coordinates
  struct Accumulator {
    double weight = 0.0, sum_x = 0.0, sum_y = 0.0, sum_intensity = 0.0, sum_level = 0.0;
    double peak_intensity = 0.0, peak_level = 0.0, min_intensity = 0.0;
    double saturated_x = 0.0, saturated_y = 0.0;
    // Positions relative to the window, so that the moments keep their precision.
    double plain_x = 0.0, plain_y = 0.0, plain_xx = 0.0, plain_yy = 0.0, plain_xy = 0.0;
    int saturated = 0, count = 0;
  };
  std::vector<Accumulator> accumulators_;
};

}  // namespace docksight::core

#include <string>

#include "docksight/detection.hpp"

namespace docksight::core {

// A detector's candidate from one blob: measurements copied, certainty and detector id set.
Detection detectionFromBlob(const BlobMeasurement& blob, double full_scale, double certainty,
                            const std::string& detector_id);

}  // namespace docksight::core
