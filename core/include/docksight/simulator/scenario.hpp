#pragma once
// Scenarios: generators of UUV poses, scene conditions and timestamps, one sample per frame.
//
//   docking      the report's simulated rendezvous (Figures 34, 45-46): nose-on approach from
//                about 11 m to 2 m with sway, heave and yaw changes, 3 m depth, somewhat turbid
//                water, LEDs at 750 mA.
//   docking-5ma  the same with the LEDs at 5 mA (Figures 47-48).
//   barge        the ground-truth matrix (ALGORITHMS section 10): ranges 2, 5, 8, 11, 13 m,
//                depths 20 m and 5 m, yaw 0-85 deg off nose-on, horizontal image positions,
//                two vertical offsets, a 5.4 deg roll mounting offset, several frames per pose.
//   static       one pose (11 m, 20 m depth, nose-on) held for many frames (Figure 35).
//   pool         a pool trial with real footage's look: a colour 720x576 camera with strong
//                barrel distortion approaches a docking station, from 8 m to 1 m, with a ring of
//                8 blue LEDs (saturated white cores in wide blue halos) around its lit white
//                interior, tiled walls behind, green-brown water. pool-white, pool-green: the
//                same with white or green LEDs. The "UUV" is the dock; the camera is on the
//                vehicle. Their own camera and dock models: scenarioModels().
//
// A closed-loop test runs, for example, docking at 20 m depth from 13 m to 2 m:
//
//     ScenarioOptions options;
//     options.depth_m = 20.0;
//     options.start_range_m = 13.0;
//     options.end_range_m = 2.0;
//     auto scenario = makeScenario("docking", options);    // Result<std::unique_ptr<Scenario>>
//     for (std::size_t i = 0; i < (*scenario)->frameCount(); ++i) {
//       ScenarioSample sample = *(*scenario)->sample(i);
//       ... render sample.pose under sample.conditions ...
//     }
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "docksight/pose.hpp"
#include "docksight/simulator/scene_conditions.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

struct ScenarioSample final {
  std::int64_t timestamp_ns = 0;
  Pose pose;
  SceneConditions conditions;
};

// Options every scenario understands. Unset optionals keep the scenario's own value; set ones
// replace it for every frame (for barge, depth_m replaces both of the matrix's depths).
struct ScenarioOptions final {
  std::uint64_t seed = 1;                   // drives sway phases, distractor placement
  // 0: the scenario's own length, which for a moving scenario is a duration (docking 24.9 s,
  // ring and pool 29.9 s), so a frame-rate change samples the same motion; else exactly this many.
  std::size_t frames = 0;
  double frame_rate_hz = 10.0;              // timestamps are frame_index / frame_rate_hz
  std::optional<double> depth_m;
  std::optional<double> start_range_m;      // docking: range at the first frame
  std::optional<double> end_range_m;        // docking: range at the last frame
  // docking: closing speed; with frames = 0 the run lasts until the end range is reached at
  // this speed (unset: the scenario's 24.9 s, about 0.36 m/s from 11 m).
  std::optional<double> approach_speed_mps;
  std::optional<double> range_m;            // static: the held range
  std::optional<double> led_current_ma;
  std::optional<double> attenuation_per_m;  // turbidity
  std::optional<double> ambient_scale;
  std::optional<double> roll_offset_deg;    // UUV mounting roll offset (barge default 5.4)
  std::optional<bool> sun_glare;
  std::optional<bool> flashing;
  std::optional<double> flash_dim_fraction; // flashing: a '0' bit's share of the light (0: off)
  std::optional<bool> clutter_structures;   // the bright structures (pool: on) behind the LEDs
  int distractor_count = 0;                 // fish / jellyfish drifting through the view
  int stray_light_count = 0;                // other lamps and their reflections, 0-50
  int frames_per_pose = 2;                  // barge: frames at each pose
  int horizontal_positions = 5;             // barge: image positions per pose, 1..10
};

class Scenario {
 public:
  virtual ~Scenario() = default;
  virtual std::string name() const = 0;
  // Empty past the end (frame_index >= frameCount()).
  virtual std::optional<ScenarioSample> sample(std::size_t frame_index) const = 0;
  virtual std::size_t frameCount() const = 0;
  // True when the UUV is set at discrete poses and held there for several frames (a ground-truth
  // matrix), false for continuous motion: a closed-loop run lets the exposure settle at each new
  // held pose before it records, as a trial's operator waits for the image to steady.
  virtual bool holdsPoses() const { return false; }
  // What a trial's operator set the exposure on for this frame, when the scenario has an
  // operator: a nominal view of the test setting (barge: the UUV nose-on on the optical axis at
  // the setting's range and depth), not the frame's own pose. Empty when it has none.
  virtual std::optional<ScenarioSample> operatorReference(std::size_t /*frame_index*/) const { return std::nullopt; }
  // True when the UUV moves continuously from one sample to the next (motion blur follows
  // it); false when the samples are still poses, one after another (a test matrix).
  virtual bool movesBetweenSamples() const { return false; }
  // The scenario camera's own exposure, when it has one (pool: the camera's auto-exposure on
  // the bright, steady pool scene holds it), in microseconds. Empty: none.
  virtual std::optional<double> cameraExposure_us() const { return std::nullopt; }
};

// The models a scenario is rendered with when none are given, as paths relative to the
// resource directory (resources/): pool's colour camera and dock. Empty for the scenarios that
// use the default configuration's models (docking, barge, static).
struct ScenarioModels final {
  std::string camera;  // e.g. "models/camera-720x576-pool.json"
  std::string uuv;     // e.g. "models/dock-ring-8blue.json"
};
std::optional<ScenarioModels> scenarioModels(const std::string& name);

// "docking", "docking-5ma", "barge", "static", "pool", "pool-white", "pool-green" or "ring"; unknown names and bad options fail with the
// reason.
Result<std::unique_ptr<Scenario>> makeScenario(const std::string& name, const ScenarioOptions& options);
std::vector<std::string> scenarioNames();
// Whether the named scenario has a trial operator who sets the exposure (Scenario::operatorReference).
bool scenarioHasOperator(const std::string& name);

}  // namespace docksight::core
