#pragma once
// Exact synthetic projections for the pose tests: the 5-LED layout, cameras, poses and
// correspondences with optional seeded Gaussian pixel noise.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "docksight/camera_model.hpp"
#include "docksight/pose.hpp"
#include "docksight/pose_solution.hpp"
#include "docksight/units.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::test {

// The Iver2-sized surrogate: nose and four fin tips (resources/models/iver2-5led.json).
inline core::UuvModel fiveLedUuv() {
  core::UuvModel uuv;
  uuv.name = "five-led";
  const auto add = [&](const char* id, double x, double y, double z) {
    core::Led led;
    led.id = id;
    led.position_m = {x, y, z};
    uuv.leds.push_back(led);
  };
  add("nose", 0.75, 0.0, 0.0);
  add("fin_top", -0.6, 0.0, -0.2);
  add("fin_starboard", -0.6, 0.2, 0.0);
  add("fin_bottom", -0.6, 0.0, 0.2);
  add("fin_port", -0.6, -0.2, 0.0);
  uuv.attitude = core::AttitudeWindow{30.0, 30.0, 90.0, 10.0};  // a vehicle that stays level, closing nose-on
  return uuv;
}

inline core::CameraModel pinholeCamera() { return core::CameraModel(696, 520, 348.0, 260.0, 956.0, 956.0); }

inline core::CameraModel flatPortCamera() {
  core::CameraModel camera = pinholeCamera();
  camera.refraction = core::FlatPortRefraction{1.33, 0.0459};
  return camera;
}

// Pose from range, bearing, elevation (deg) and roll, pitch, yaw (deg).
inline core::Pose makePose(double range_m, double bearing_deg, double elevation_deg, double roll_deg, double pitch_deg,
                           double yaw_deg) {
  core::Pose pose;
  pose.position_m = core::Pose::positionFromSpherical(range_m, core::degToRad(bearing_deg), core::degToRad(elevation_deg));
  pose.roll_rad = core::degToRad(roll_deg);
  pose.pitch_rad = core::degToRad(pitch_deg);
  pose.yaw_rad = core::wrapAngle(core::degToRad(yaw_deg));
  return pose;
}

// Correspondences of the given LEDs through camera.project, with N(0, sigma^2) noise per pixel
// coordinate when `rng` is given. Empty when an LED does not project.
inline std::vector<core::Correspondence> project(const core::CameraModel& camera, const core::UuvModel& uuv,
                                                 const core::Pose& pose, const std::vector<std::size_t>& leds,
                                                 double sigma_px = 1.0, std::mt19937_64* rng = nullptr) {
  std::vector<core::Correspondence> result;
  std::normal_distribution<double> noise(0.0, sigma_px);
  for (std::size_t index : leds) {
    const auto pixel = camera.project(pose.toCamera(uuv.leds[index].position_m));
    if (!pixel) return {};
    core::Correspondence c;
    c.led_index = index;
    c.pixel = *pixel;
    if (rng != nullptr) c.pixel += Eigen::Vector2d(noise(*rng), noise(*rng));
    c.sigma_px = sigma_px;
    result.push_back(c);
  }
  return result;
}

inline std::vector<std::size_t> firstLeds(std::size_t n) {
  std::vector<std::size_t> leds(n);
  for (std::size_t i = 0; i < n; ++i) leds[i] = i;
  return leds;
}

// Largest angle difference (rad, wrapped) and position difference (m).
inline double angleError(const core::Pose& a, const core::Pose& b) {
  return std::max({std::abs(core::wrapAngle(a.roll_rad - b.roll_rad)), std::abs(core::wrapAngle(a.pitch_rad - b.pitch_rad)),
                   std::abs(core::wrapAngle(a.yaw_rad - b.yaw_rad))});
}
inline double positionError(const core::Pose& a, const core::Pose& b) { return (a.position_m - b.position_m).norm(); }

}  // namespace docksight::test
