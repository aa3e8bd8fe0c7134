#pragma once
// CheckerboardRenderer: what the docking camera sees of a planar calibration checkerboard held
// in the water, for testing in-water calibration. Every pixel is rendered by tracing its ray
// with CameraModel::unproject (so lens distortion and the flat port's refraction are exact),
// intersecting the board's plane and reading the printed pattern there; pixels that straddle
// an edge are supersampled. The water dims the board and veils it with its own background
// light (Beer-Lambert over the ray's water path), the lens blurs it a little, and the sensor
// adds shot and read noise (the docking scene's sensor model).
//
//     CheckerboardRenderer renderer(camera, pattern);
//     CheckerboardRenderRequest request;
//     request.board_pose = ...;                     // board axes to camera axes
//     request.exposure_us = renderer.autoExposure_us(request);
//     Result<Frame> frame = renderer.render(request);
//     auto corners = renderer.cornerPixels(request.board_pose);  // where project() puts them
//
// The board's axes are CheckerboardPattern's; Pose maps them to camera axes as it maps a
// UUV's body axes (A = Rz(psi) Ry(theta) Rx(phi)). Only SceneConditions' water, ambient-light
// and sensor fields apply. Same request, same pixels.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "docksight/calibration/checkerboard_pattern.hpp"
#include "docksight/camera_model.hpp"
#include "docksight/frame.hpp"
#include "docksight/pose.hpp"
#include "docksight/simulator/scene_conditions.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

// Printed matte board: white paper and black toner reflect this share of the light.
inline constexpr double kBoardWhiteReflectance = 0.85;
inline constexpr double kBoardBlackReflectance = 0.04;

struct CheckerboardRenderRequest final {
  Pose board_pose;                  // board axes to camera axes; the printed face looks along -z
  SceneConditions conditions;
  double exposure_us = 10000.0;     // 1 us .. 2 s
  double gain_db = 0.0;             // 0 .. the sensor's maximum
  std::uint64_t seed = 1;           // noise stream; combined with frame_index
  std::uint64_t frame_index = 0;
  std::int64_t timestamp_ns = 0;
};

class CheckerboardRenderer final {
 public:
  CheckerboardRenderer(CameraModel camera, CheckerboardPattern pattern);

  // Empty when the camera and the pattern are usable, otherwise why not.
  std::optional<std::string> problem() const;

  // One frame (no UUV truth attached). Fails on a bad model, pose, conditions or exposure.
  Result<Frame> render(const CheckerboardRenderRequest& request) const;

  // True pixel of every inner corner (pattern order): CameraModel::project of the board point;
  // empty where the camera cannot image it.
  std::vector<std::optional<Eigen::Vector2d>> cornerPixels(const Pose& board_pose) const;

  // Radiance reaching the camera along `ray`: the board's where it meets the printed face,
  // else the water background. For tests and exposure.
  double radiance_nit(const Ray& ray, const CheckerboardRenderRequest& request) const;

  // An exposure that brings the white squares at the board's centre to `white_fraction` of
  // full scale, clamped to [1 us, 2 s] and rounded to whole microseconds.
  double autoExposure_us(const CheckerboardRenderRequest& request, double white_fraction = 0.7) const;

  const CameraModel& camera() const { return camera_; }
  const CheckerboardPattern& pattern() const { return pattern_; }

 private:
  CameraModel camera_;
  CheckerboardPattern pattern_;
};

}  // namespace docksight::core
