// Milliseconds per LED identification by the geometry identifier's rule (identifyByLayout, with
// the layout analysis the identifier keeps between frames), for two layouts:
//  - `vehicle`: the five-LED UUV, every LED the hull does not hide (or three, for the
//    three-candidate case) projected at a few ranges, plus seeded random clutter points,
//    shuffled among the LEDs;
//  - `ring`: the 8-LED docking ring seen from a rolled, off-axis camera, plus clutter.
// Counters on the ring count exact identities: an ambiguous ring's assignment may be a symmetric
// image of the truth.
// `prior` 0 is a cold start (no pose known), 1 a tracking frame whose prior is the true pose
// moved by a few centimetres and a degree. The counters say how many LEDs the rule assigned,
// how many of them were right and whether it reported
// the identification ambiguous, so that changes can be compared for results as well as time.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "docksight/camera_model.hpp"
#include "docksight/detection.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/pose/led_visibility.hpp"
#include "docksight/units.hpp"
#include "geometry_identifier.hpp"
#include "layout_analysis.hpp"
#include "layout_assignment.hpp"

using namespace docksight;

namespace {

struct Scene final {
  core::CameraModel camera{696, 520, 348.0, 260.0, 956.0, 956.0};
  core::UuvModel uuv;
  core::Pose truth;
  std::vector<core::Detection> detections;
  std::vector<int> truth_led;  // per detection: the LED it shows, -1 for clutter
};

core::UuvModel loadModel(const std::string& file) {
  const std::string path = std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/" + file;
  auto model = core::loadUuvModel(path);
  if (!model) throw std::runtime_error("bench_identification: " + model.error());
  return model.value();
}

// Of `leds`, those the hull does not hide, plus clutter up to `candidates` detections.
void addDetections(Scene& s, const std::vector<std::size_t>& leds, std::size_t candidates, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::pair<Eigen::Vector2d, int>> points;
  const Eigen::Vector3d camera_in_body = core::cameraInBody_m(s.truth);
  for (std::size_t j : leds) {
    if (core::predictLed(s.truth, s.uuv.leds[j], s.uuv.hull, s.camera, camera_in_body, 0.0, 0.0).visibility ==
        core::LedVisibility::Hidden)
      continue;
    const auto pixel = s.camera.project(s.truth.toCamera(s.uuv.leds[j].position_m));
    if (!pixel) throw std::runtime_error("bench_identification: an LED does not project");
    points.emplace_back(*pixel, static_cast<int>(j));
  }
  while (points.size() < candidates)
    points.emplace_back(Eigen::Vector2d(u(rng) * s.camera.width_px, u(rng) * s.camera.height_px), -1);
  std::shuffle(points.begin(), points.end(), rng);
  for (const auto& [pixel, led] : points) {
    core::Detection d;
    d.centroid_px = cv::Point2d(pixel.x(), pixel.y());
    d.area_px = 30.0;
    d.mean_intensity = 240.0;
    d.certainty = 1.0;
    s.detections.push_back(d);
    s.truth_led.push_back(led);
  }
}

Scene vehicleScene(std::size_t candidates, double range_m) {
  Scene s;
  s.uuv = loadModel("iver2-5led.json");
  s.truth.position_m = core::Pose::positionFromSpherical(range_m, core::degToRad(3.0), core::degToRad(-2.0));
  s.truth.roll_rad = core::degToRad(5.4);
  s.truth.pitch_rad = core::degToRad(2.0);
  s.truth.yaw_rad = core::wrapAngle(core::degToRad(178.0));  // nose-on, 5 deg off the line of sight
  // Three candidates: nose and two fins (a partial view); otherwise every LED plus clutter.
  const std::vector<std::size_t> leds =
      candidates <= 3 ? std::vector<std::size_t>{0, 2, 3} : std::vector<std::size_t>{0, 1, 2, 3, 4};
  addDetections(s, leds, candidates, 20180155u + candidates);
  return s;
}

// The ring faces the camera along body x; the camera sees it from off its axis, rolled.
Scene ringScene(std::size_t candidates, double range_m) {
  Scene s;
  s.uuv = loadModel("dock-ring-8blue.json");
  s.truth.position_m = core::Pose::positionFromSpherical(range_m, core::degToRad(4.0), core::degToRad(2.0));
  s.truth.roll_rad = core::degToRad(20.0);
  s.truth.pitch_rad = core::degToRad(8.0);
  s.truth.yaw_rad = core::wrapAngle(core::degToRad(170.0));
  addDetections(s, {0, 1, 2, 3, 4, 5, 6, 7}, candidates, 20260801u + candidates);
  return s;
}

core::Pose perturbed(const core::Pose& truth) {
  core::Pose prior = truth;
  prior.position_m += Eigen::Vector3d(0.03, -0.02, 0.02);
  prior.yaw_rad += core::degToRad(1.0);
  prior.roll_rad -= core::degToRad(1.0);
  return prior;
}

void run(benchmark::State& state, const Scene& s, plugins::geometry::LedAssignmentOptions options, bool with_prior) {
  options.max_candidates = s.detections.size();
  auto layout = plugins::geometry::analyseLayout(s.uuv, options.symmetry_tolerance_m, plugins::geometry::kMaxLayoutLeds);
  if (!layout) {
    state.SkipWithError(layout.error().c_str());
    return;
  }
  const std::optional<core::Pose> prior = with_prior ? std::optional<core::Pose>(perturbed(s.truth)) : std::nullopt;
  plugins::geometry::LayoutAssignment last;
  for (auto _ : state) {
    auto result = plugins::geometry::identifyByLayout(s.detections, s.uuv, layout.value(), s.camera, options, prior);
    if (!result) {
      state.SkipWithError(result.error().c_str());
      return;
    }
    last = std::move(result).value();
    benchmark::DoNotOptimize(last);
  }
  std::size_t correct = 0;
  for (const core::Correspondence& c : last.correspondences)
    for (std::size_t i = 0; i < s.detections.size(); ++i)
      if (s.detections[i].centroid_px.x == c.pixel.x() && s.detections[i].centroid_px.y == c.pixel.y() &&
          s.truth_led[i] == static_cast<int>(c.led_index))
        ++correct;
  state.counters["assigned"] = static_cast<double>(last.correspondences.size());
  state.counters["correct"] = static_cast<double>(correct);
  state.counters["ambiguous"] = last.ambiguous ? 1.0 : 0.0;
}

plugins::geometry::LedAssignmentOptions defaultOptions() {
  return plugins::geometry::geometryParameterBinder().defaults().assignment;
}

void vehicle(benchmark::State& state) {
  const Scene s = vehicleScene(static_cast<std::size_t>(state.range(0)), static_cast<double>(state.range(1)));
  run(state, s, defaultOptions(), state.range(2) != 0);
}

// The ring with no attitude assumption at all, so its roll is ambiguous: `correct` counts exact
// identities, and an ambiguous ring's assignment may be a symmetric image of the truth.
void ring(benchmark::State& state) {
  const Scene s = ringScene(static_cast<std::size_t>(state.range(0)), static_cast<double>(state.range(1)));
  plugins::geometry::LedAssignmentOptions options = defaultOptions();
  options.max_roll_deg = 180.0;
  options.max_pitch_deg = 90.0;
  options.max_yaw_offset_deg = 180.0;
  options.attitude_sigma_deg = 0.0;
  run(state, s, options, state.range(2) != 0);
}

}  // namespace

BENCHMARK(vehicle)
    ->ArgsProduct({{3, 5, 8, 12, 15}, {4, 10, 20}, {0, 1}})
    ->ArgNames({"candidates", "range_m", "prior"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(ring)->ArgsProduct({{8, 16, 24}, {2, 6, 12}, {0, 1}})->ArgNames({"candidates", "range_m", "prior"})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
