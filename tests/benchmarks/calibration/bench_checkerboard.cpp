// The checkerboard calibration's costs: rendering one board frame through the flat port (both
// report camera sizes), finding its corners, and the two fits on 24 views of exact corners.
#include <benchmark/benchmark.h>

#include "docksight/calibration/checkerboard_calibration.hpp"
#include "docksight/calibration/checkerboard_corners.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/simulator/checkerboard_poses.hpp"
#include "docksight/simulator/checkerboard_renderer.hpp"

using namespace docksight::core;

namespace {

CheckerboardPattern pattern25mm() {
  CheckerboardPattern pattern;
  pattern.square_m = 0.025;
  return pattern;
}

std::optional<CameraModel> camera(const char* name) {
  auto model = loadCameraModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/" + name + ".json");
  if (!model) return std::nullopt;
  return model.value();
}

void renderBoard(benchmark::State& state, const char* camera_name) {
  const auto model = camera(camera_name);
  if (!model) return state.SkipWithError("camera model not found");
  CheckerboardRenderer renderer(*model, pattern25mm());
  CheckerboardRenderRequest request;
  request.board_pose = checkerboardPoses(*model, pattern25mm(), 1, 1).value()[0];
  request.exposure_us = renderer.autoExposure_us(request);
  for (auto _ : state) {
    auto frame = renderer.render(request);
    benchmark::DoNotOptimize(frame);
  }
}

void findCorners(benchmark::State& state, const char* camera_name) {
  const auto model = camera(camera_name);
  if (!model) return state.SkipWithError("camera model not found");
  CheckerboardRenderer renderer(*model, pattern25mm());
  CheckerboardRenderRequest request;
  request.board_pose = checkerboardPoses(*model, pattern25mm(), 1, 1).value()[0];
  request.exposure_us = renderer.autoExposure_us(request);
  const auto frame = renderer.render(request);
  if (!frame) return state.SkipWithError(frame.error().c_str());
  for (auto _ : state) {
    auto corners = findCheckerboardCorners(frame->image, frame->significant_bits, pattern25mm());
    benchmark::DoNotOptimize(corners);
  }
}

void fitBoth(benchmark::State& state) {
  const auto model = camera("camera-696x520");
  if (!model) return state.SkipWithError("camera model not found");
  CheckerboardRenderer renderer(*model, pattern25mm());
  const auto poses = checkerboardPoses(*model, pattern25mm(), 24, 3);
  if (!poses) return state.SkipWithError(poses.error().c_str());
  std::vector<CheckerboardView> views;
  for (const Pose& pose : poses.value()) {
    CheckerboardView view;
    for (const auto& pixel : renderer.cornerPixels(pose)) view.corners_px.push_back(*pixel);
    views.push_back(std::move(view));
  }
  for (auto _ : state) {
    auto fit = calibrateCheckerboard(views, pattern25mm(), model->width_px, model->height_px, {});
    benchmark::DoNotOptimize(fit);
  }
}

}  // namespace

BENCHMARK_CAPTURE(renderBoard, 696x520, "camera-696x520")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(renderBoard, 1392x1040, "camera-1392x1040")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(findCorners, 696x520, "camera-696x520")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(findCorners, 1392x1040, "camera-1392x1040")->Unit(benchmark::kMillisecond);
BENCHMARK(fitBoth)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
