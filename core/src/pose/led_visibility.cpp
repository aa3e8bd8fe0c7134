#include "docksight/pose/led_visibility.hpp"

#include <algorithm>
#include <cmath>

namespace docksight::core {

namespace {

// The line of sight starts this far in front of the LED along its axis, so that an LED on the
// hull's surface (the nose on the front cap) does not hide itself.
constexpr double kLedStandoff_m = 0.01;

}  // namespace

Eigen::Vector3d cameraInBody_m(const Pose& pose) { return pose.rotation().transpose() * (-pose.position_m); }

bool segmentMeetsCylinder(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double radius_m,
                          double half_length_m) {
  if (!(radius_m > 0.0) || !(half_length_m > 0.0)) return false;
  const Eigen::Vector3d v = end - start;
  double lo = 0.0, hi = 1.0;
  // Between the end caps.
  if (std::abs(v.x()) < 1e-15) {
    if (std::abs(start.x()) > half_length_m) return false;
  } else {
    double t1 = (-half_length_m - start.x()) / v.x();
    double t2 = (half_length_m - start.x()) / v.x();
    if (t1 > t2) std::swap(t1, t2);
    lo = std::max(lo, t1);
    hi = std::min(hi, t2);
  }
  if (!(lo < hi)) return false;
  // Inside the infinite cylinder y^2 + z^2 <= r^2.
  const double a = v.y() * v.y() + v.z() * v.z();
  const double b = 2.0 * (start.y() * v.y() + start.z() * v.z());
  const double c = start.y() * start.y() + start.z() * start.z() - radius_m * radius_m;
  if (a < 1e-15) return c <= 0.0;
  const double discriminant = b * b - 4.0 * a * c;
  if (discriminant < 0.0) return false;
  const double root = std::sqrt(discriminant);
  lo = std::max(lo, (-b - root) / (2.0 * a));
  hi = std::min(hi, (-b + root) / (2.0 * a));
  return lo < hi;
}

PredictedLed predictLed(const Pose& pose, const Led& led, const Hull& hull, const CameraModel& camera,
                        const Eigen::Vector3d& camera_in_body_m, double margin_m, double image_margin_px) {
  return predictLed(pose.rotation(), pose.position_m, led, hull, camera, camera_in_body_m, margin_m, image_margin_px);
}

PredictedLed predictLed(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& position_m, const Led& led,
                        const Hull& hull, const CameraModel& camera, const Eigen::Vector3d& camera_in_body_m,
                        double margin_m, double image_margin_px) {
  PredictedLed predicted;
  const Eigen::Vector3d camera_point = position_m + rotation * led.position_m;
  if (!(camera_point.x() > 0.0)) return predicted;
  predicted.pixel = camera.project(camera_point);
  if (!predicted.pixel || !predicted.pixel->allFinite()) {
    predicted.pixel.reset();
    return predicted;
  }
  const Eigen::Vector2d& px = *predicted.pixel;
  const double w = camera.width_px, h = camera.height_px;
  const bool outside = px.x() < -image_margin_px || px.y() < -image_margin_px || px.x() > w + image_margin_px ||
                       px.y() > h + image_margin_px;
  if (outside) return predicted;
  const bool near_border = px.x() < image_margin_px || px.y() < image_margin_px ||
                           px.x() > w - image_margin_px || px.y() > h - image_margin_px;

  const Eigen::Vector3d axis =
      led.direction.norm() > 0.0 ? Eigen::Vector3d(led.direction.normalized()) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d start = led.position_m + kLedStandoff_m * axis;
  const Eigen::Vector3d sight = camera_in_body_m - start;
  const double length = sight.norm();
  if (!(length > 0.0)) return predicted;
  const double half_length = 0.5 * hull.length_m;
  // Deep behind the hull: hidden.
  if (segmentMeetsCylinder(start, camera_in_body_m, hull.radius_m - margin_m, half_length - margin_m))
    return predicted;
  // Clear of the hull by the margin (ignoring the first stretch next to the LED, which an LED
  // mounted on the hull always has): visible.
  const double skip = std::min(2.0 * margin_m / length, 1.0);
  const bool grazes = segmentMeetsCylinder(start + skip * sight, camera_in_body_m, hull.radius_m + margin_m,
                                           half_length + margin_m);
  predicted.visibility = (grazes || near_border) ? LedVisibility::Uncertain : LedVisibility::Visible;
  return predicted;
}

}  // namespace docksight::core
