// Seconds per calibration fit (core::calibrate: pairing, Levenberg-Marquardt, rejection, a second
// pairing and fit) on synthetic barge-like observations: 1200 frames, about 5 LEDs each, seen
// through the shipped flat-port camera with the calibration constant 1 % off, the principal point
// 5 px off and the LEDs 5 mm off, with 0.1 px noise. Arguments: which terms are fitted (0 focal +
// principal point, 1 with the LEDs, 2 everything: focal, principal point, k1, k2, port, LEDs).
// The counters give the observations and parameters, and the fitted calibration constant's error.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "docksight/calibration/calibration.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/units.hpp"

using namespace docksight;

namespace {

struct World {
  core::CameraModel believed_camera;
  core::UuvModel believed_uuv;
  core::CameraModel true_camera;
  std::vector<core::CalibrationFrame> frames;
};

const World& world() {
  static const World w = [] {
    World w;
    auto camera = core::loadCameraModel(DOCKSIGHT_RESOURCE_DIR "/models/camera-696x520.json");
    auto uuv = core::loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json");
    if (!camera || !uuv) throw std::runtime_error("bench_calibration_fit: the shipped models do not load");
    w.believed_camera = camera.value();
    w.believed_uuv = uuv.value();
    w.true_camera = w.believed_camera;
    w.true_camera.fx_px = w.true_camera.fy_px = w.believed_camera.fx_px * 1.01;
    w.true_camera.p0_px += 5.0;
    w.true_camera.q0_px -= 4.0;
    core::UuvModel true_uuv = w.believed_uuv;
    std::mt19937_64 rng(15);
    std::uniform_real_distribution<double> offset(-0.005, 0.005);
    for (auto& led : true_uuv.leds) led.position_m += Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    std::normal_distribution<double> noise(0.0, 0.1);
    for (double range : {2.0, 5.0, 8.0, 11.0, 13.0})
      for (double bearing : {-14.0, -7.0, 0.0, 7.0, 14.0})
        for (double elevation_rad : {0.0, -0.1})
          for (double yaw_off : {0.0, 15.0, 30.0, 45.0, 60.0, 75.0})
            for (int repeat = 0; repeat < 4; ++repeat) {
              core::CalibrationFrame frame;
              frame.frame = w.frames.size();
              frame.truth_pose.position_m =
                  core::Pose::positionFromSpherical(range, core::degToRad(bearing), elevation_rad);
              frame.truth_pose.roll_rad = core::degToRad(5.4);
              frame.truth_pose.yaw_rad = core::wrapAngle(core::degToRad(180.0 + bearing + yaw_off));
              for (const auto& led : true_uuv.leds) {
                const auto pixel = w.true_camera.project(frame.truth_pose.toCamera(led.position_m));
                const bool visible = pixel && w.true_camera.contains(*pixel);
                frame.led_visible.push_back(visible);
                if (visible) frame.detections_px.push_back(*pixel + Eigen::Vector2d(noise(rng), noise(rng)));
              }
              w.frames.push_back(frame);
            }
    return w;
  }();
  return w;
}

void BM_CalibrationFit(benchmark::State& state) {
  const World& w = world();
  core::CalibrationOptions options;
  options.selection.leds = state.range(0) >= 1;
  options.selection.distortion = options.selection.port = state.range(0) >= 2;
  double fx_error_pct = 0.0;
  std::size_t observations = 0;
  Eigen::Index parameters = 0;
  for (auto _ : state) {
    auto result = core::calibrate(w.frames, w.believed_camera, w.believed_uuv, options);
    if (!result) {
      state.SkipWithError(result.error().c_str());
      return;
    }
    fx_error_pct = 100.0 * (result->fit.camera.fx_px / w.true_camera.fx_px - 1.0);
    observations = result->association.observations.size();
    parameters = result->fit.parameters.size();
    benchmark::DoNotOptimize(result->fit.values.data());
  }
  state.counters["frames"] = static_cast<double>(w.frames.size());
  state.counters["observations"] = static_cast<double>(observations);
  state.counters["parameters"] = static_cast<double>(parameters);
  state.counters["fx_error_pct"] = fx_error_pct;
}
BENCHMARK(BM_CalibrationFit)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
