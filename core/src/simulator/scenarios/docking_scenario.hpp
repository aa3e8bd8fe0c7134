#pragma once
// The simulated rendezvous (report section 5.3, Figures 34 and 45-48): the UUV approaches
// nose-on from about 11 m to 2 m while swaying, heaving and changing yaw, at 3 m depth in
// somewhat turbid water; LEDs at 750 mA, or 5 mA for the low-power variant.
#include "docksight/simulator/scenario.hpp"
#include "scenario_defaults.hpp"

namespace docksight::core::simulator {

inline constexpr double kDockingStartRange_m = 11.0;
inline constexpr double kDockingEndRange_m = 2.0;
// Figures 45-48 show about 250 images at 10 Hz: the approach lasts 24.9 s at any frame rate.
inline constexpr double kDockingDuration_s = 24.9;
// Sway and heave amplitudes grow with range (kept inside the field of view) up to a maximum.
inline constexpr double kDockingSwayPerRange = 0.05;
inline constexpr double kDockingSwayMax_m = 0.5;
inline constexpr double kDockingHeavePerRange = 0.025;
inline constexpr double kDockingHeaveMax_m = 0.25;
inline constexpr double kDockingYawAmplitude_deg = 8.0;
inline constexpr double kDockingPitchAmplitude_deg = 2.0;
inline constexpr double kDockingSwayPeriod_s = 11.0;
inline constexpr double kDockingHeavePeriod_s = 8.0;
inline constexpr double kDockingYawPeriod_s = 14.0;

class DockingScenario final : public Scenario {
 public:
  DockingScenario(std::string name, const ScenarioOptions& options, double led_current_ma);
  std::string name() const override { return name_; }
  std::optional<ScenarioSample> sample(std::size_t frame_index) const override;
  std::size_t frameCount() const override { return timing_.frames; }
  bool movesBetweenSamples() const override { return true; }

 private:
  std::string name_;
  ScenarioOptions options_;
  SceneConditions conditions_;
  ApproachTiming timing_;
  double start_range_m_ = kDockingStartRange_m;
  double end_range_m_ = kDockingEndRange_m;
  double roll_offset_rad_ = 0.0;
  double phase_sway_ = 0.0, phase_heave_ = 0.0, phase_yaw_ = 0.0, phase_pitch_ = 0.0;
};

}  // namespace docksight::core::simulator
