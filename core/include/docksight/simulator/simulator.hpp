#pragma once
// SceneRenderer: renders what the docking camera sees of the UUV's LEDs underwater, with the
// ground truth attached. The physical model (LED emission, Beer-Lambert attenuation, forward
// scatter, ambient light with depth, hull occlusion, sensor noise and saturation) is described
// in README.md (The simulator) with every constant.
//
// Typical use (a detector or tracker test):
//
//     SceneRenderer renderer(camera, uuv);
//     RenderRequest request;
//     request.pose.position_m = {8.0, 0.0, 0.0};
//     request.pose.yaw_rad = degToRad(180.0);          // nose-on
//     request.exposure_us = renderer.autoExposure_us(request);
//     Result<Frame> frame = renderer.render(request);  // frame->truth holds pose and LED pixels
//
// Output is a pure function of the request: the same request (seed and frame_index included)
// gives the same pixels. A renderer caches the per-row background of the last conditions, so
// it is cheap to call repeatedly; it is not thread-safe (use one per thread).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "docksight/camera_model.hpp"
#include "docksight/frame.hpp"
#include "docksight/ground_truth.hpp"
#include "docksight/pose.hpp"
#include "docksight/simulator/scene_conditions.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

struct RenderRequest final {
  Pose pose;                          // UUV in camera axes (nose-on: yaw 180 deg)
  SceneConditions conditions;
  double exposure_us = 10000.0;       // > 0
  double gain_db = 0.0;               // >= 0
  std::uint64_t seed = 1;             // noise stream; combined with frame_index
  std::uint64_t frame_index = 0;      // frame number: noise, flashing and Frame::sequence
  std::int64_t timestamp_ns = 0;      // stamped on the frame; moves the distractors
  // Pose at the end of the exposure (`pose` is at its start and is the frame's truth). Used
  // only with ImageEffects::motion_blur; unset: the UUV is still during the exposure.
  std::optional<Pose> end_pose;
};

// What real footage has that the ideal camera does not. All off by default, and off they
// leave every frame exactly as without them. The model and its constants: README, "The
// simulator", Image effects.
struct ImageEffects final {
  // The pose integrated over the exposure (RenderRequest::end_pose): sub-poses at most
  // kMotionBlurStep_px of LED travel apart, at most kMaxMotionBlurSteps.
  bool motion_blur = false;
  // Fixed-pattern noise, drawn once from camera_seed and the same in every frame: per-pixel
  // gain (photo-response non-uniformity, RMS fraction) and offset (dark-signal
  // non-uniformity, RMS electrons, zero mean).
  double prnu_fraction = 0.0;
  double dsnu_e = 0.0;
  // Share of the pixels with a large dark current, at positions fixed by camera_seed; each
  // one's current is drawn once, uniformly within +-50 % of hot_pixel_dark_current_e_per_s.
  double hot_pixel_fraction = 0.0;
  double hot_pixel_dark_current_e_per_s = 2000.0;
  // The lens blur widens toward the field edge: sigma(r) = sigma0 (1 + g (r / r_corner)^2),
  // r the distance from the principal point, r_corner that of the farthest image corner.
  double edge_psf_growth = 0.0;
  // One seed, one camera: another seed is another sensor's fixed patterns.
  std::uint64_t camera_seed = 1;

  static constexpr double kMotionBlurStep_px = 0.5;
  static constexpr int kMaxMotionBlurSteps = 64;
  static constexpr double kMaxPrnu_fraction = 0.5;
  static constexpr double kMaxDsnu_e = 1000.0;
  static constexpr double kMaxHotPixel_fraction = 0.05;
  static constexpr double kMaxHotPixelDarkCurrent_e_per_s = 1.0e7;
  static constexpr double kMaxEdgePsfGrowth = 20.0;

  bool fixedPatterns() const { return prnu_fraction > 0.0 || dsnu_e > 0.0 || hot_pixel_fraction > 0.0; }
  // Empty when every value is in range, otherwise which one is not and why.
  std::optional<std::string> validate() const;
  bool operator==(const ImageEffects&) const = default;
};

// How one LED appears in a frame (the renderer's own account, for tests and diagnostics).
struct LedAppearance final {
  bool in_front = false;              // in front of the camera and projectable
  bool lit = false;                   // enabled, current > 0 and not flashed off
  double flash_share = 1.0;           // share of its light in this frame (SceneConditions::flashShareOf)
  bool emitting_towards_camera = false;
  double occlusion_depth_m = 0.0;     // how far inside the hull the line of sight passes (>0: hidden)
  double halo_fraction = 1.0;         // share of the glow that still reaches the camera
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double range_m = 0.0;
  double off_axis_angle_rad = 0.0;    // angle between the LED axis and the camera
};

class SceneRenderer final {
 public:
  SceneRenderer(CameraModel camera, UuvModel uuv);
  ~SceneRenderer();
  SceneRenderer(SceneRenderer&&) noexcept;
  SceneRenderer& operator=(SceneRenderer&&) noexcept;
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Empty when the camera, UUV model are usable, otherwise why not.
  std::optional<std::string> problem() const;

  // Sets the image effects for the frames that follow and builds the camera's fixed patterns
  // (once per camera seed and size, not per frame). Out-of-range values are refused and the
  // previous effects kept.
  Status setImageEffects(const ImageEffects& effects);
  const ImageEffects& imageEffects() const;

  // One frame with Frame::truth set. Fails with a message on a bad camera/UUV model, a bad
  // pose, bad conditions or a non-positive exposure.
  Result<Frame> render(const RenderRequest& request);

  // The ground truth alone (no pixels): the true pose and each LED's projected pixel and
  // visibility. Pixels are CameraModel::project of the true pose.
  GroundTruth groundTruth(const RenderRequest& request) const;
  std::vector<LedAppearance> appearance(const RenderRequest& request) const;

  // An exposure that brings the brightest visible LED's peak pixel to `peak_fraction` of full
  // scale at the request's gain (a sensible operator's setting), clamped to [1 us, 2 s].
  // Returns the longest exposure when no LED is visible.
  double autoExposure_us(const RenderRequest& request, double peak_fraction = 0.8) const;

  // Radiance of the water background (ambient light and backscatter) at image row `row_px`
  // under `conditions`, in cd/m^2. Useful to place a distractor at a known contrast.
  double backgroundRadiance_nit(const SceneConditions& conditions, double row_px) const;

  const CameraModel& camera() const;
  const UuvModel& uuv() const;

  static constexpr double kMinExposure_us = 1.0;
  static constexpr double kMaxExposure_us = 2.0e6;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace docksight::core
