#pragma once
// The other way round from the vehicle scenarios: the camera rides on the UUV and homes on a
// docking station's ring of 8 white LEDs, 1 m across (models/dock-ring-8white.json; the "UUV"
// of the pose is the ring, nose-on when it faces the camera). The approach runs from 15 m to
// 1 m in coastal water, off the ring's axis (seen obliquely at first, lining up on the way in)
// and rolling: the vehicle turns about its axis as it comes in, so that the ring's roll, which
// its symmetry hides, sweeps through more than one eighth of a turn. No dock structures: the
// ring stands in open water.
#include <string>

#include "docksight/simulator/scenario.hpp"
#include "scenario_defaults.hpp"

namespace docksight::core::simulator {

// A wide camera (the pool's 720x576 colour camera, 72 deg across with strong barrel distortion):
// the metre-wide ring fills a 30 deg field from 2 m in.
inline constexpr const char* kRingCameraModel = "models/camera-720x576-pool.json";
inline constexpr const char* kRingModel = "models/dock-ring-8white.json";
inline constexpr double kRingDuration_s = 29.9;  // 300 frames at 10 Hz: about 0.47 m/s
inline constexpr double kRingStartRange_m = 15.0;
inline constexpr double kRingEndRange_m = 1.0;
// Coastal water clear enough for the ring to be seen from its start range; dim daylight at
// 10 m depth; the ring's lights at 700 mA.
inline constexpr double kRingDepth_m = 10.0;
inline constexpr double kRingAttenuation_per_m = 0.15;
inline constexpr double kRingAmbientScale = 6e-4;
inline constexpr double kRingLedCurrent_mA = 700.0;
// Off the axis: the ring is seen 25 deg obliquely at the start range and 5 deg at the end,
// 6 % of the range to the side (and 3 % below), with a slow sway around that line.
inline constexpr double kRingStartObliquity_deg = 25.0;
inline constexpr double kRingEndObliquity_deg = 5.0;
inline constexpr double kRingSideFraction = 0.06;
inline constexpr double kRingBelowFraction = 0.03;
inline constexpr double kRingSwayPerRange = 0.02;
inline constexpr double kRingSwayMax_m = 0.2;
inline constexpr double kRingSwayPeriod_s = 10.0;
// Rolling: a steady 4 deg/s with a 10 deg, 6 s oscillation on top; pitch wobbles 3 deg.
inline constexpr double kRingRollRate_deg_s = 4.0;
inline constexpr double kRingRollAmplitude_deg = 10.0;
inline constexpr double kRingRollPeriod_s = 6.0;
inline constexpr double kRingPitchAmplitude_deg = 3.0;
inline constexpr double kRingPitchPeriod_s = 8.0;

class RingScenario final : public Scenario {
 public:
  explicit RingScenario(const ScenarioOptions& options);
  std::string name() const override { return "ring"; }
  std::optional<ScenarioSample> sample(std::size_t frame_index) const override;
  std::size_t frameCount() const override { return timing_.frames; }
  bool movesBetweenSamples() const override { return true; }

 private:
  ScenarioOptions options_;
  SceneConditions conditions_;
  ApproachTiming timing_;
  double start_range_m_ = kRingStartRange_m;
  double end_range_m_ = kRingEndRange_m;
  double phase_sway_ = 0.0, phase_roll_ = 0.0, phase_pitch_ = 0.0, start_roll_rad_ = 0.0;
  double side_sign_ = 1.0;
};

}  // namespace docksight::core::simulator
