#include "docksight/calibration/checkerboard_calibration.hpp"

#include <algorithm>
#include <cmath>

#include "calibration_fits.hpp"

namespace docksight::core {

const ParameterEstimate* CameraFit::parameter(const std::string& name) const {
  for (const ParameterEstimate& estimate : parameters)
    if (estimate.name == name) return &estimate;
  return nullptr;
}

bool inEdgeBand(const Eigen::Vector2d& pixel, int width_px, int height_px, double band_fraction) {
  return pixel.x() < band_fraction * width_px || pixel.x() > (1.0 - band_fraction) * width_px ||
         pixel.y() < band_fraction * height_px || pixel.y() > (1.0 - band_fraction) * height_px;
}

FieldDisagreement edgeDisagreement(const CameraModel& reference, const CameraModel& model, double range_m,
                                   double step_px, double band_fraction) {
  FieldDisagreement result;
  result.range_m = range_m;
  if (!(range_m > 0.0) || !(step_px >= 1.0)) return result;
  double sum2 = 0.0;
  for (double y = 0.0; y <= reference.height_px - 1.0; y += step_px) {
    for (double x = 0.0; x <= reference.width_px - 1.0; x += step_px) {
      const Eigen::Vector2d pixel(x, y);
      if (!inEdgeBand(pixel, reference.width_px, reference.height_px, band_fraction)) continue;
      const auto ray = reference.unproject(pixel);
      if (!ray || !(ray->direction.x() > 0.0) || !(range_m > ray->origin_m.x())) continue;
      const Eigen::Vector3d point = ray->origin_m + (range_m - ray->origin_m.x()) / ray->direction.x() * ray->direction;
      const auto imaged = model.project(point);
      if (!imaged) continue;
      const double length = (*imaged - pixel).norm();
      sum2 += length * length;
      result.max_px = std::max(result.max_px, length);
      ++result.pixels;
    }
  }
  if (result.pixels > 0) result.rms_px = std::sqrt(sum2 / static_cast<double>(result.pixels));
  return result;
}

ResidualSummary reprojectionResiduals(const CameraModel& camera, const CheckerboardPattern& pattern,
                                      const std::vector<CheckerboardView>& views, const std::vector<Pose>& poses,
                                      std::vector<double>* view_rms_px, double unprojectable_px) {
  ResidualSummary summary;
  double sum2 = 0.0, edge_sum2 = 0.0;
  if (view_rms_px) view_rms_px->clear();
  for (std::size_t v = 0; v < views.size() && v < poses.size(); ++v) {
    double view_sum2 = 0.0;
    const auto& corners = views[v].corners_px;
    for (std::size_t i = 0; i < corners.size() && i < static_cast<std::size_t>(pattern.cornerCount()); ++i) {
      const auto pixel = camera.project(poses[v].toCamera(pattern.corner_m(static_cast<int>(i))));
      const double length = pixel ? (*pixel - corners[i]).norm() : unprojectable_px;
      sum2 += length * length;
      view_sum2 += length * length;
      summary.max_px = std::max(summary.max_px, length);
      ++summary.points;
      if (inEdgeBand(corners[i], camera.width_px, camera.height_px)) {
        edge_sum2 += length * length;
        summary.edge_max_px = std::max(summary.edge_max_px, length);
        ++summary.edge_points;
      }
    }
    if (view_rms_px) view_rms_px->push_back(corners.empty() ? 0.0 : std::sqrt(view_sum2 / static_cast<double>(corners.size())));
  }
  if (summary.points > 0) summary.rms_px = std::sqrt(sum2 / static_cast<double>(summary.points));
  if (summary.edge_points > 0) summary.edge_rms_px = std::sqrt(edge_sum2 / static_cast<double>(summary.edge_points));
  return summary;
}

Result<CheckerboardCalibration> calibrateCheckerboard(const std::vector<CheckerboardView>& views,
                                                      const CheckerboardPattern& pattern, int width_px,
                                                      int height_px, const CheckerboardCalibrationOptions& options) {
  if (auto why = pattern.validate()) return Status::error("checkerboard: " + *why);
  if (width_px < 2 || height_px < 2 || static_cast<double>(width_px) * height_px > kMaxImagePixels)
    return Status::error("image size " + std::to_string(width_px) + "x" + std::to_string(height_px) + " is not usable");
  if (!(options.water_index >= 1.0 && options.water_index <= 2.0))
    return Status::error("water index must be 1 to 2, got " + shortNumber(options.water_index));
  if (views.size() < kMinCalibrationViews)
    return Status::error("the board was found in " + std::to_string(views.size()) + " view" +
                         (views.size() == 1 ? "" : "s") + "; a calibration needs at least " +
                         std::to_string(kMinCalibrationViews) + ", at different ranges and tilts");
  for (const CheckerboardView& view : views) {
    if (view.corners_px.size() != static_cast<std::size_t>(pattern.cornerCount()))
      return Status::error(view.name + ": " + std::to_string(view.corners_px.size()) + " corners, the " +
                           pattern.patternText() + " pattern has " + std::to_string(pattern.cornerCount()));
    for (const Eigen::Vector2d& corner : view.corners_px)
      if (!corner.allFinite() || corner.x() < -0.5 || corner.y() < -0.5 || corner.x() > width_px - 0.5 ||
          corner.y() > height_px - 0.5)
        return Status::error(view.name + ": a corner lies outside the " + std::to_string(width_px) + "x" +
                             std::to_string(height_px) + " image");
  }

  CheckerboardCalibration calibration;
  calibration.model = options.model;
  auto pinhole = calibration::fitPinhole(views, pattern, width_px, height_px, options.equal_focal);
  if (!pinhole) return pinhole.status();
  calibration.pinhole = std::move(pinhole).value();
  if (options.model == CalibrationModel::Refractive) {
    auto refractive = calibration::fitRefractive(views, pattern, calibration.pinhole, options.water_index,
                                                 options.equal_focal);
    if (!refractive) return refractive.status();
    calibration.refractive = std::move(refractive).value();
  }
  return calibration;
}

}  // namespace docksight::core
