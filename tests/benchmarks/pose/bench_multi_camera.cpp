// Microseconds per multi-camera solve (Annex B) of 2 cameras x 5 LEDs (the shipped rig, 1 m
// baseline, UUV at 6 m and at 13 m): the least squares alone (build and Newton from the
// previous frame's pose), the whole solve with and without the refinement over both cameras,
// with a prior and on a cold start, on pinhole cameras and through the rig's flat-port models.
// The figure to hold: the whole solve with a prior, at most 20 us on one core.
#include <benchmark/benchmark.h>

#include "docksight/io/rig_file.hpp"
#include "docksight/pose/camera_rig.hpp"
#include "docksight/pose/multi_camera_lsq.hpp"
#include "docksight/pose/multi_camera_pose.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "docksight/units.hpp"

using namespace docksight;

namespace {

core::UuvModel fiveLedUuv() {
  core::UuvModel uuv;
  const double xyz[5][3] = {{0.75, 0, 0}, {-0.6, 0, -0.2}, {-0.6, 0.2, 0}, {-0.6, 0, 0.2}, {-0.6, -0.2, 0}};
  for (const auto& p : xyz) {
    core::Led led;
    led.id = "led" + std::to_string(uuv.leds.size());
    led.position_m = {p[0], p[1], p[2]};
    uuv.leds.push_back(led);
  }
  return uuv;
}

struct RigScene final {
  core::CameraRig rig;
  core::UuvModel uuv = fiveLedUuv();
  core::Pose truth;
  core::Pose previous;
  core::MultiCameraSolverInput input;
  std::vector<core::PoseObservations> obs;
  std::vector<core::RigView> views;
};

// `flat_port` false: the rig's cameras as plain pinholes.
std::unique_ptr<RigScene> makeScene(bool flat_port, double range_m) {
  auto s = std::make_unique<RigScene>();
  auto rig = core::loadCameraRig(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/rig-2cam-1m.json");
  if (!rig) throw std::runtime_error(rig.error());
  s->rig = rig.value();
  if (!flat_port)
    for (auto& c : s->rig.cameras) c.camera.refraction.reset();
  s->truth.position_m = core::Pose::positionFromSpherical(range_m, core::degToRad(1.0), core::degToRad(-1.0));
  s->truth.roll_rad = core::degToRad(2.0);
  s->truth.pitch_rad = core::degToRad(1.0);
  s->truth.yaw_rad = core::degToRad(175.0);
  s->previous = s->truth;
  s->previous.yaw_rad += core::degToRad(2.0);
  s->previous.roll_rad -= core::degToRad(1.0);
  s->previous.position_m *= 1.01;
  s->input.uuv = &s->uuv;
  s->obs.reserve(s->rig.cameras.size());
  for (const core::RigCamera& camera : s->rig.cameras) {
    core::CameraSightings sightings;
    sightings.camera_name = camera.name;
    sightings.camera = &camera.camera;
    sightings.mount = camera.mount;
    const core::Pose seen = core::poseInCamera(camera.mount, s->truth);
    for (std::size_t i = 0; i < s->uuv.leds.size(); ++i) {
      core::Correspondence c;
      c.led_index = i;
      c.pixel = *camera.camera.project(seen.toCamera(s->uuv.leds[i].position_m));
      c.sigma_px = 0.2;
      sightings.correspondences.push_back(c);
    }
    core::SolverInput one{&camera.camera, &s->uuv, sightings.correspondences, std::nullopt};
    s->obs.push_back(core::preparePoseObservations(one).value());
    core::RigView view;
    view.camera = &camera.camera;
    view.observations = &s->obs.back();
    view.rotation = camera.mount.rotation();
    view.position_m = camera.mount.position_m;
    s->views.push_back(view);
    s->input.cameras.push_back(std::move(sightings));
  }
  return s;
}

// The multi-camera plugin's defaults (metadata.json).
core::MultiCameraPoseOptions pluginDefaults(bool refine) {
  core::MultiCameraPoseOptions o;
  o.refine = refine;
  o.max_reprojection_rms_px = 4.0;
  o.ambiguity_ratio = 2.0;
  o.solver_id = "multi-camera";
  return o;
}

void annexB(benchmark::State& state) {
  const auto s = makeScene(false, static_cast<double>(state.range(0)));
  core::MultiCameraLsq lsq;
  const Eigen::Vector3d start(s->previous.roll_rad, s->previous.pitch_rad, s->previous.yaw_rad);
  int iterations = 0;
  for (auto _ : state) {
    (void)lsq.setObservations(s->views);
    const core::WattLsqResult r = lsq.solve(start);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.pose.position_m);
  }
  state.counters["groups"] = lsq.groupCount();
  state.counters["iterations"] = iterations;
}

// Arguments: range (m), refine (0/1), flat port (0/1), prior (0/1).
void fullSolve(benchmark::State& state) {
  auto s = makeScene(state.range(2) != 0, static_cast<double>(state.range(0)));
  if (state.range(3) != 0) s->input.prior = s->previous;
  const core::MultiCameraPoseOptions options = pluginDefaults(state.range(1) != 0);
  double error_m = 0.0;
  for (auto _ : state) {
    auto solved = core::solveMultiCameraPose(s->input, options);
    if (!solved || !solved->valid) {
      state.SkipWithError("the solve failed");
      break;
    }
    error_m = (solved->pose.position_m - s->truth.position_m).norm();
    benchmark::DoNotOptimize(solved);
  }
  state.counters["position_error_m"] = error_m;
}

}  // namespace

BENCHMARK(annexB)->Arg(6)->Arg(13)->ArgName("range_m")->Unit(benchmark::kMicrosecond);
BENCHMARK(fullSolve)
    ->ArgsProduct({{6, 13}, {0, 1}, {0, 1}, {1}})
    ->ArgNames({"range_m", "refine", "flat_port", "prior"})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(fullSolve)->Args({13, 1, 1, 0})->ArgNames({"range_m", "refine", "flat_port", "prior"})->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
