#pragma once
// A docking trial in a pool, as real footage shows it (issue 16): a colour 720x576 camera with
// strong barrel distortion on the approaching vehicle, a docking station with a ring of 8 LEDs
// 1 m across around its brightly lit white interior, tiled walls and floor, green-brown water.
// The LEDs near enough image as saturated white cores in wide coloured halos; the interior
// saturates at the exposure that shows them. The "UUV" of the pose is the dock (nose-on: its
// mouth facing the camera), approached from 8 m to 1 m with lateral motion and the vehicle's
// attitude wobble. pool: blue LEDs; pool-white, pool-green: the same dock with white or green
// LEDs (their own uuv.json).
#include <string>

#include "docksight/simulator/scenario.hpp"
#include "scenario_defaults.hpp"

namespace docksight::core::simulator {

inline constexpr const char* kPoolCameraModel = "models/camera-720x576-pool.json";
inline constexpr double kPoolDuration_s = 29.9;  // 300 frames at 10 Hz
inline constexpr double kPoolStartRange_m = 8.0;
inline constexpr double kPoolEndRange_m = 1.0;
// The dock at 1.5 m depth in a daylit outdoor pool; green-brown water (algae, tannins).
inline constexpr double kPoolDepth_m = 1.5;
inline constexpr double kPoolAttenuation_per_m = 0.12;
inline constexpr double kPoolAmbientScale = 0.0033;
inline constexpr double kPoolLedCurrent_mA = 700.0;
// The dock's lights are three-emitter modules behind clear windows.
inline constexpr double kPoolLedFluxScale = 3.0;
// The lit interior, its face plate and the tiles (an overcast outdoor pool).
inline constexpr double kPoolInteriorRadiance_nit = 400.0;
inline constexpr double kPoolPlateRadiance_nit = 12.0;
inline constexpr double kPoolTileRadiance_nit = 45.0;
// The lens's and the dome port's veiling glare around the LEDs.
inline constexpr double kPoolGlareFraction = 0.10;
inline constexpr double kPoolGlareWidth_rad = 0.02;
// The camera's own exposure (its average-metering auto-exposure on the bright pool scene, which
// barely changes over the approach).
inline constexpr double kPoolCameraExposure_us = 20000.0;
// Lateral motion and the vehicle's attitude wobble.
inline constexpr double kPoolSwayPerRange = 0.06;
inline constexpr double kPoolSwayMax_m = 0.35;
inline constexpr double kPoolHeavePerRange = 0.03;
inline constexpr double kPoolHeaveMax_m = 0.2;
inline constexpr double kPoolYawAmplitude_deg = 5.0;
inline constexpr double kPoolPitchAmplitude_deg = 3.0;
inline constexpr double kPoolRollAmplitude_deg = 4.0;
inline constexpr double kPoolSwayPeriod_s = 9.0;
inline constexpr double kPoolHeavePeriod_s = 7.0;
inline constexpr double kPoolWobblePeriod_s = 5.0;

class PoolScenario final : public Scenario {
 public:
  PoolScenario(std::string name, const ScenarioOptions& options);
  std::string name() const override { return name_; }
  std::optional<ScenarioSample> sample(std::size_t frame_index) const override;
  std::size_t frameCount() const override { return timing_.frames; }
  bool movesBetweenSamples() const override { return true; }
  std::optional<double> cameraExposure_us() const override { return kPoolCameraExposure_us; }

 private:
  std::string name_;
  ScenarioOptions options_;
  SceneConditions conditions_;
  ApproachTiming timing_;
  double start_range_m_ = kPoolStartRange_m;
  double end_range_m_ = kPoolEndRange_m;
  double phase_sway_ = 0.0, phase_heave_ = 0.0, phase_yaw_ = 0.0, phase_pitch_ = 0.0, phase_roll_ = 0.0;
};

}  // namespace docksight::core::simulator
