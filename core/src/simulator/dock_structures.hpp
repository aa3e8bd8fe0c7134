#pragma once
// Bright extended structures seen behind the LEDs (SceneConditions::structures): the lit white
// interior of a docking station (a funnel opening inside the LED ring, sharp-rimmed), the face
// plate around its mouth, soft reflections of the LEDs on the interior beside them, and the
// tiled pool wall behind and floor below, every line of sight through the water's veil. Each
// pixel's ray (the camera model's, distortion included) is traced through this geometry in the
// UUV's body axes: these are what a colour detector must reject, so they are drawn as real
// surfaces, not blobs.
#include <array>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "docksight/camera_model.hpp"
#include "docksight/pose.hpp"
#include "docksight/simulator/scene_conditions.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core::simulator {

// One LED's reflection spot on the interior: its centre in body axes, its radiance in nit and
// the share of that radiance in each channel relative to a neutral surface's (B, G, R).
struct ReflectionSpot final {
  Eigen::Vector3d centre_body_m = Eigen::Vector3d::Zero();
  double radiance_nit = 0.0;
  std::array<float, 3> colour_bgr{1.0f, 1.0f, 1.0f};
};

class DockStructures final {
 public:
  // Caches the ray of every pixel (once per camera; the undistortion is iterative).
  void prepare(const CameraModel& camera);
  // Radiance seen by each pixel in B, G, R (neutral-equivalent nit per channel: a grey surface
  // of L nit gives L in each), water attenuation and veil included. `veil_nit_by_row` is the
  // water's own radiance per image row (what a line of sight that hits nothing sees).
  // `attenuation_bgr_per_m` is each channel's beam attenuation.
  void render(const Pose& pose, const SceneConditions& conditions, const std::vector<ReflectionSpot>& spots,
              const std::vector<double>& veil_nit_by_row, const std::array<double, 3>& attenuation_bgr_per_m,
              cv::Mat3f& radiance_bgr) const;
  // Where LED `led`'s reflection sits on the interior (beside the LED, just inside the rim).
  static Eigen::Vector3d reflectionCentre_body_m(const BrightStructures& structures, const Eigen::Vector3d& led_body_m);

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<Eigen::Vector3f> rays_;  // unit directions in camera axes; zero: no ray
};

}  // namespace docksight::core::simulator
