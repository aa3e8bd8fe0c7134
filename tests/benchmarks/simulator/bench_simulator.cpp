// Time to render one frame at the report camera's full (1392x1040) and used (696x520) sizes,
// for a docking pose with and without distractors and sun glare, and with every image effect on
// (the UUV closing at 0.5 m/s and swaying at 0.3 m/s during the exposure, fixed-pattern noise,
// hot pixels, edge blur). Goal: < 20 ms at 1392x1040. And the pool scenario's colour 720x576
// frame (three channels, the dock and pool traced per pixel) at 8 m and 2 m.
#include <benchmark/benchmark.h>

#include <numbers>

#include "docksight/io/model_files.hpp"
#include "docksight/simulator/scenario.hpp"
#include "docksight/simulator/simulator.hpp"

using namespace docksight::core;

namespace {

void renderFrame(benchmark::State& state, const char* camera_name, double range_m, bool busy, bool effects = false) {
  auto camera = loadCameraModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/" + camera_name + ".json");
  auto uuv = loadUuvModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/iver2-5led.json");
  if (!camera || !uuv) {
    state.SkipWithError("models not found");
    return;
  }
  SceneRenderer renderer(camera.value(), uuv.value());
  RenderRequest request;
  request.pose.position_m = {range_m, 0.2, -0.1};
  request.pose.yaw_rad = std::numbers::pi + 0.2;
  request.conditions.depth_m = 5.0;
  if (busy) {
    request.conditions.sun_glare = true;
    for (int i = 0; i < 6; ++i)
      request.conditions.distractors.push_back(Distractor::inWater({2.0 + i, 0.3 * (i - 3), 0.2}, 0.1, 500.0));
  }
  // The exposure controller's working point: LEDs saturated into 40-70 px blobs.
  request.exposure_us = renderer.autoExposure_us(request) * 30.0;
  if (effects) {
    ImageEffects all;
    all.motion_blur = true;
    all.prnu_fraction = 0.01;
    all.dsnu_e = 5.0;
    all.hot_pixel_fraction = 0.0005;
    all.edge_psf_growth = 0.5;
    if (!renderer.setImageEffects(all)) {
      state.SkipWithError("image effects refused");
      return;
    }
    const Eigen::Vector3d velocity_m_per_s(-0.5, 0.3, 0.0);
    request.end_pose = request.pose;
    request.end_pose->position_m += velocity_m_per_s * request.exposure_us * 1e-6;
    state.counters["exposure_ms"] = request.exposure_us * 1e-3;
  }
  std::uint64_t frame = 0;
  for (auto _ : state) {
    request.frame_index = frame++;
    auto result = renderer.render(request);
    benchmark::DoNotOptimize(result);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void renderPoolFrame(benchmark::State& state, const char* scenario_name, std::size_t frame_index) {
  const auto models = scenarioModels(scenario_name);
  auto scenario = makeScenario(scenario_name, {});
  if (!models || !scenario) {
    state.SkipWithError("no such scenario");
    return;
  }
  auto camera = loadCameraModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/" + models->camera);
  auto uuv = loadUuvModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/" + models->uuv);
  if (!camera || !uuv) {
    state.SkipWithError("models not found");
    return;
  }
  SceneRenderer renderer(camera.value(), uuv.value());
  const ScenarioSample sample = *scenario.value()->sample(frame_index);
  RenderRequest request;
  request.pose = sample.pose;
  request.conditions = sample.conditions;
  request.exposure_us = scenario.value()->cameraExposure_us().value_or(10000.0);
  (void)renderer.render(request);  // the per-pixel rays are cached once per camera
  std::uint64_t frame = 0;
  for (auto _ : state) {
    request.frame_index = frame++;
    auto result = renderer.render(request);
    benchmark::DoNotOptimize(result);
  }
  state.counters["range_m"] = sample.pose.position_m.norm();
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK_CAPTURE(renderPoolFrame, pool_720x576_8m, "pool", 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(renderPoolFrame, pool_720x576_2m, "pool", 257)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(renderFrame, full_1392x1040_8m, "camera-1392x1040", 8.0, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(renderFrame, full_1392x1040_2m, "camera-1392x1040", 2.0, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(renderFrame, full_1392x1040_busy, "camera-1392x1040", 8.0, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(renderFrame, used_696x520_8m, "camera-696x520", 8.0, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(renderFrame, used_696x520_busy, "camera-696x520", 8.0, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(renderFrame, full_1392x1040_8m_effects, "camera-1392x1040", 8.0, false, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(renderFrame, full_1392x1040_2m_effects, "camera-1392x1040", 2.0, false, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(renderFrame, used_696x520_8m_effects, "camera-696x520", 8.0, false, true)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
