#pragma once
// In-water camera calibration from views of a checkerboard through the flat port.
//
// Two fits of the same corners. First OpenCV's pinhole calibration (cv::calibrateCamera:
// focal, principal point, Brown distortion k1 k2 p1 p2 k3, a pose per view): what the report
// tried, and what a flat port defeats, since the refracted rays do not meet in one point
// (ALGORITHMS section 9); its residuals, largest at the edge of the field, say how much. Then
// DockSight's refractive model (camera_model.hpp) fitted from that start by Levenberg-Marquardt:
// focal C (or fx, fy), principal point, k1, k2 and the port distance, the water index held at
// the given value, and every view's board pose; each parameter with its 1-sigma uncertainty
// (the inverse of the normal matrix's intrinsic block after the poses are eliminated, scaled
// by the residual variance).
//
//     auto frames = findCheckerboards("dive/", pattern);           // checkerboard_views.hpp
//     auto fit = calibrateCheckerboard(frames->views, pattern, frames->width_px,
//                                      frames->height_px, {});
//     fit->refractive->camera ... fit->pinhole.residuals.edge_rms_px ...
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "docksight/calibration/checkerboard_pattern.hpp"
#include "docksight/camera_model.hpp"
#include "docksight/pose.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

// Fewer views than this do not separate focal length, port distance and board range.
inline constexpr std::size_t kMinCalibrationViews = 4;
// "The edge of the image": corners within this share of the width (or height) of a side.
inline constexpr double kEdgeBandFraction = 0.15;

enum class CalibrationModel { Refractive = 1, Pinhole };

// One frame's corners, in the pattern's order; `name` says which frame ("frame 12", a file).
struct CheckerboardView final {
  std::string name;
  std::vector<Eigen::Vector2d> corners_px;
};

struct CheckerboardCalibrationOptions final {
  CalibrationModel model = CalibrationModel::Refractive;  // which fit `chosen()` returns
  double water_index = 1.33;  // held fixed by the refractive fit
  bool equal_focal = true;    // fx = fy (the report's single calibration constant C)
};

// Reprojection residuals (fitted minus found corner), overall and at the edge band.
struct ResidualSummary final {
  std::size_t points = 0;
  double rms_px = 0.0;   // root mean square of the residual lengths
  double max_px = 0.0;
  std::size_t edge_points = 0;
  double edge_rms_px = 0.0;  // 0 when no corner lies in the band
  double edge_max_px = 0.0;
};

struct ParameterEstimate final {
  std::string name;   // focal_px, fx_px, p0_px, k1, port_distance_m, ...
  double value = 0.0;
  double sigma = 0.0; // 1-sigma; 0 for a parameter held fixed
  bool fixed = false;
};

struct CameraFit final {
  CameraModel camera;
  std::vector<ParameterEstimate> parameters;
  ResidualSummary residuals;
  std::vector<Pose> board_poses;       // per view, board axes to camera axes
  std::vector<double> view_rms_px;     // per view
  int iterations = 0;
  const ParameterEstimate* parameter(const std::string& name) const;
};

struct CheckerboardCalibration final {
  CameraFit pinhole;
  std::optional<CameraFit> refractive;  // absent when the options asked for the pinhole model
  CalibrationModel model = CalibrationModel::Refractive;
  const CameraFit& chosen() const { return model == CalibrationModel::Refractive && refractive ? *refractive : pinhole; }
};

// Fits the views (each with every corner of `pattern`) for a camera of width x height pixels.
// Fails with the reason on too few views, a view of the wrong size, options out of range, or a
// fit that does not converge to a usable camera.
Result<CheckerboardCalibration> calibrateCheckerboard(const std::vector<CheckerboardView>& views,
                                                      const CheckerboardPattern& pattern, int width_px,
                                                      int height_px, const CheckerboardCalibrationOptions& options);

// Residuals of `camera` with the views' board poses; a corner the camera cannot image counts
// as a residual of `unprojectable_px`.
ResidualSummary reprojectionResiduals(const CameraModel& camera, const CheckerboardPattern& pattern,
                                      const std::vector<CheckerboardView>& views, const std::vector<Pose>& poses,
                                      std::vector<double>* view_rms_px = nullptr, double unprojectable_px = 1e3);

// How differently two cameras image the world at one range: for a grid of pixels (every
// `step_px`) in the edge band of `reference`, the point at `range_m` along the optical axis on
// that pixel's ray, projected by `model`. A pinhole fitted to boards at arm's length and a
// flat-port model can agree on the boards' corners and still disagree by pixels at the edge
// of the field at docking ranges: the port's rays do not meet in one point, so no pinhole
// fits every range at once.
struct FieldDisagreement final {
  double range_m = 0.0;
  std::size_t pixels = 0;
  double rms_px = 0.0;
  double max_px = 0.0;
};
FieldDisagreement edgeDisagreement(const CameraModel& reference, const CameraModel& model, double range_m,
                                   double step_px = 8.0, double band_fraction = kEdgeBandFraction);

// True when a pixel lies in the edge band of a width x height image.
bool inEdgeBand(const Eigen::Vector2d& pixel_px, int width_px, int height_px, double band_fraction = kEdgeBandFraction);

}  // namespace docksight::core
