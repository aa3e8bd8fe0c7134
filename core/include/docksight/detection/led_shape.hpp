#pragma once
// What an LED's blob looks like, as rules both detectors apply to their blobs: an LED imaged
// as a saturated core inside a wide glow is one LED at the core's centre; a blob larger than
// any LED without such a core is a lit surface; a blob much longer than wide (after the
// lens's distortion is undone) is an edge or a line. Each rule's number is a parameter of the
// detector's metadata.json; areas are stated at the reference camera (scene_scale.hpp).
#include <opencv2/core/mat.hpp>

#include "docksight/camera_model.hpp"
#include "docksight/detection/blob_finder.hpp"

namespace docksight::core {

struct LedShapeRules final {
  // A blob at least this many times the area of its saturated pixels is a core in its halo:
  // its centroid is the core's (0: centroids are never moved to the core).
  double halo_area_ratio{};
  // Blobs larger than this (reference px) are LEDs only as a halo around a compact core.
  double surface_min_area_px{};
  // Blobs whose principal axes (after undistortion) differ by more than this ratio are not
  // LEDs (0: no limit) ...
  double max_elongation{};
  // ... when they have at least this many pixels (reference px); smaller ones have too few
  // pixels for a shape.
  double elongation_min_area_px{};
};

enum class LedShape {
  Spot = 1,  // an LED: keep the blob's centroid
  Halo,      // an LED: a saturated core in its glow; the centroid moves to the core
  Surface,   // too large for an LED and no compact core: a lit surface
  Line,      // too elongated: an edge, a line, an arc of a ring
};

struct LedShapeAssessment final {
  LedShape shape = LedShape::Spot;
  cv::Point2d centroid_px;  // where the LED is (Spot, Halo)
  double elongation = 1.0;  // ratio of the principal axes after undistortion
};

// `camera` may be null (no undistortion); `scale`: sceneScale() of the camera.
LedShapeAssessment assessLedShape(const BlobMeasurement& blob, const CameraModel* camera, double scale,
                                  const LedShapeRules& rules);

// Principal-axis ratio of the blob's pixel spread, with the lens's distortion undone around
// its centroid (the local Jacobian of the undistortion applied to the spread).
double undistortedElongation(const BlobMeasurement& blob, const CameraModel* camera);

// Radius at which `channel` falls below `level` around `centre`: the mean over eight
// directions, each walked at most `max_radius_px`. 0 when the centre itself is below.
double glowRadius_px(const cv::Mat& channel, const cv::Point2d& centre, double level, int max_radius_px);

// True when `channel` at the blob's centroid is brighter, by more than `margin` (pixel units),
// than at eight points around it just outside the blob (half its bounding box's larger side
// plus 2 px), each read as a 3 x 3 mean. An LED, or a ring of gradient around one, is; a hit
// on the edge or the corner of a lit surface has the brighter surface beside it.
bool centrallyPeaked(const cv::Mat& channel, const BlobMeasurement& blob, double margin);

// How far the blob's centre stands out from the brightest of those points off its column (six:
// a CCD's bloom streak runs up and down the column from a saturated core), as a share of how far
// it stands above `background` (the frame's water level, sampledMedian()):
// (centre - brightest around) / (centre - background), each a 3 x 3 mean. Below 0 when a point
// around is brighter; -1 when the centre is no brighter than the background or outside the
// image. A light stands out from its surroundings by most of its height above the water, in
// dark water or in daylight; a bump on a lit surface (a reflection of the lights, the rim of a
// lit interior) by a few percent. `min_reach_px`: the points lie at least this far out (a
// saturated core's glow: its surroundings are beyond it).
double centralPeakContrast(const cv::Mat& channel, const BlobMeasurement& blob, double background,
                           double min_reach_px = 0.0);

// The same height judged against the level the blob sits on, for a blob on a raised background:
// (centre - brightest around) / (centre - local background), the local background the median of
// eight points twice as far out as those around (each a 3 x 3 mean). It applies when that
// background stands higher above `background` (the frame's water level, sampledMedian()) than
// the blob stands above it; a blob on the water, or on a glow lower than its own height, gets 1
// (the frame-level rule above judges it). A light is compact: its glow falls to the background
// within the first ring, so it keeps most of its height (0.6-1) on a daylit or lit background
// too; a gentle bump of a mottled bright background (daylight near the surface, a lit wall) is
// still rising at the first ring and keeps under half. -1 when the centre is no brighter than
// its local background.
double localPeakContrast(const cv::Mat& channel, const BlobMeasurement& blob, double background,
                         double min_reach_px = 0.0);

// The median of an 8- or 16-bit single-channel image over every fourth pixel of every fourth
// row (16-bit levels binned by 64): the water and the walls fill most of a frame.
double sampledMedian(const cv::Mat& channel);

bool isLed(LedShape shape);

}  // namespace docksight::core
