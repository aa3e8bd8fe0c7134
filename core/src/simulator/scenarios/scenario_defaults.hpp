#pragma once
// Shared pieces of the scenarios: the report's water and light conditions by test, and the
// fish and stray lights that drift through the view.
#include <cstdint>
#include <vector>

#include "docksight/simulator/scenario.hpp"

namespace docksight::core::simulator {

// Barge trials, Bedford Basin in October (ALGORITHMS section 10): harbour water, 100 mA.
inline constexpr double kBargeAttenuation_per_m = 0.10;
inline constexpr double kBargeLedCurrent_mA = 100.0;
inline constexpr double kBargeRollOffset_deg = 5.4;      // measured mounting offset
// Simulated docking (report section 5.3): 3 m depth, "somewhat turbid" water, 750 mA.
inline constexpr double kDockingDepth_m = 3.0;
inline constexpr double kDockingAttenuation_per_m = 0.80;
// Daylight at the docking trial relative to the barge trials' bright day: overcast and late.
inline constexpr double kDockingAmbientScale = 6e-4;
inline constexpr double kDockingLedCurrent_mA = 750.0;
inline constexpr double kDockingLowLedCurrent_mA = 5.0;
// Fish seen by ambient light are a few times brighter than the water behind them (Figure 5).
inline constexpr double kFishContrast = 3.0;

// The bright structures --clutter-structures switches on in a scenario that has none of its own
// (docking, barge, static): the lit interior's radiance, which sets the others'.
inline constexpr double kClutterInteriorRadiance_nit = 60000.0;
BrightStructures clutterStructures(const SceneConditions& conditions);

// Conditions common to every scenario, with the options applied on top of `base`.
SceneConditions applyOptions(SceneConditions base, const ScenarioOptions& options);
// `count` fish in the water in front of the camera, placed and moving by `seed`, with
// brightness relative to the background at the conditions' depth.
std::vector<Distractor> driftingFish(int count, std::uint64_t seed, const SceneConditions& conditions);
// `count` stray lights in the water in front of the camera, placed and moving by `seed`: lamps
// about as intense as the UUV's LEDs at the conditions' current and, every other one, a dimmer
// and broader reflection. What an identifier must not take for an LED.
std::vector<Distractor> strayLights(int count, std::uint64_t seed, const SceneConditions& conditions);
// Checks the options every scenario shares.
std::optional<std::string> commonOptionsProblem(const ScenarioOptions& options);
std::int64_t timestampOf_ns(std::size_t frame_index, double frame_rate_hz);
// A straight approach in time: from the start range at t = 0 to the end range at duration_s,
// sampled by `frames` frames at the options' frame rate (the last at or just before the end).
// Motion is defined in time, so a faster camera samples the same approach more densely.
struct ApproachTiming final {
  double duration_s = 0.0;
  std::size_t frames = 0;
  // 0 at the start, 1 at the end (and after it).
  double progressAt(double time_s) const;
};
// `options.frames` when set fixes the frames, the motion lasting until the last of them; else,
// with approach_speed_mps (when `speed_applies`), the time to close from start to end at that
// speed; else `default_duration_s`.
ApproachTiming approachTiming(const ScenarioOptions& options, double start_range_m, double end_range_m,
                              double default_duration_s, bool speed_applies = true);
// The range of a straight approach from start to end at `progress` (0..1).
double approachRange_m(double progress, double start_range_m, double end_range_m);
// A sinusoidal sway (or heave) that grows with range up to a limit: min(limit, per_range x
// range) x sin(2 pi t / period + phase), the motion of a vehicle holding station less well far out.
double rangeScaledOscillation_m(double range_m, double per_range, double limit_m, double time_s, double period_s,
                                double phase_rad);

}  // namespace docksight::core::simulator
