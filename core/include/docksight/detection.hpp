#pragma once
// One LED candidate found by a detector, or the fusion of several detectors' candidates.
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

namespace docksight::core {

struct Detection final {
  cv::Point2d centroid_px;            // intensity-weighted over the blob's pixels
  double area_px = 0.0;               // pixels in the blob after erode/dilate
  double mean_intensity = 0.0;        // raw pixel units of the detector's input
  double peak_intensity = 0.0;        // raw pixel units
  double full_scale = 255.0;          // the largest possible pixel value of the input
  double saturated_fraction = 0.0;    // fraction of blob pixels at full scale
  cv::Rect bounding_box;
  // An LED seen as a saturated core in a glow: the glow's radius around the core (0: no glow
  // measured). Fusion takes other candidates within it as the same LED.
  double halo_radius_px = 0.0;
  double certainty = 0.0;             // 0..1
  std::vector<std::string> detectors; // ids of the detectors that found it, best first

  bool foundBy(const std::string& detector_id) const;
};

}  // namespace docksight::core
