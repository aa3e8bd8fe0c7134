// Milliseconds per LED identification (the geometry identifier's assignLedsByLayout) for 3, 5, 8 and 12 candidate
// detections: the five model LEDs (all, or three for the three-candidate case) projected at
// a few ranges, plus seeded random clutter points in the image, shuffled among the LEDs. The
// counters say how many LEDs the rule assigned and how many of them were right, so runs of
// different P3P implementations can be compared for results as well as for time.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "docksight/camera_model.hpp"
#include "docksight/detection.hpp"
#include "docksight/io/model_files.hpp"
#include "geometry_identifier.hpp"
#include "layout_assignment.hpp"
#include "docksight/units.hpp"

using namespace docksight;

namespace {

struct Scene final {
  core::CameraModel camera{696, 520, 348.0, 260.0, 956.0, 956.0};
  core::UuvModel uuv;
  std::vector<core::Detection> detections;
  std::vector<int> truth_led;  // per detection: the LED it shows, -1 for clutter
};

core::UuvModel loadModel() {
  const std::string path = std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/iver2-5led.json";
  auto model = core::loadUuvModel(path);
  if (!model) throw std::runtime_error("bench_identification: " + model.error());
  return model.value();
}

Scene makeScene(std::size_t candidates, double range_m) {
  Scene s;
  s.uuv = loadModel();
  core::Pose truth;
  truth.position_m = core::Pose::positionFromSpherical(range_m, core::degToRad(3.0), core::degToRad(-2.0));
  truth.roll_rad = core::degToRad(5.4);
  truth.pitch_rad = core::degToRad(2.0);
  truth.yaw_rad = core::wrapAngle(core::degToRad(165.0));
  // Three candidates: nose and two fins (a partial view); otherwise every LED plus clutter.
  const std::vector<std::size_t> leds =
      candidates <= 3 ? std::vector<std::size_t>{0, 2, 3} : std::vector<std::size_t>{0, 1, 2, 3, 4};
  std::mt19937_64 rng(20180155u + candidates);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::pair<Eigen::Vector2d, int>> points;
  for (std::size_t j : leds) {
    const auto pixel = s.camera.project(truth.toCamera(s.uuv.leds[j].position_m));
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
  return s;
}

void identification(benchmark::State& state) {
  const auto candidates = static_cast<std::size_t>(state.range(0));
  const double range_m = static_cast<double>(state.range(1));
  const Scene s = makeScene(candidates, range_m);
  plugins::geometry::LedAssignmentOptions options =
      plugins::geometry::geometryParameterBinder().defaults().assignment;
  options.max_candidates = candidates;
  std::size_t assigned = 0, correct = 0;
  for (auto _ : state) {
    auto result = plugins::geometry::assignLedsByLayout(s.detections, s.uuv, s.camera, options);
    if (!result) {
      state.SkipWithError(result.error().c_str());
      return;
    }
    assigned = result->size();
    correct = 0;
    for (const core::Correspondence& c : result.value())
      for (std::size_t i = 0; i < s.detections.size(); ++i)
        if (s.detections[i].centroid_px.x == c.pixel.x() && s.detections[i].centroid_px.y == c.pixel.y() &&
            s.truth_led[i] == static_cast<int>(c.led_index))
          ++correct;
    benchmark::DoNotOptimize(result);
  }
  state.counters["assigned"] = static_cast<double>(assigned);
  state.counters["correct"] = static_cast<double>(correct);
}

}  // namespace

BENCHMARK(identification)
    ->ArgsProduct({{3, 5, 8, 12}, {4, 10, 20}})
    ->ArgNames({"candidates", "range_m"})
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
