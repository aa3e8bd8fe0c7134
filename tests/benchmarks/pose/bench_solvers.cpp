// Microseconds per pose solve for 3, 4 and 5 LEDs on the same exact synthetic inputs:
// Annex A (watt-lsq) from the previous frame's pose, the maximum-likelihood refinement, the
// full watt-lsq plugin's solve, and OpenCV's SQPnP, EPnP and iterative solvePnP on the same (P, Q).
// Per P3P call: enumerateP3P (both overloads) against cv::solveP3P (AP3P and P3P) on two of
// the three-LED groups the identification tries (group 0: nose and two fins; 1: three fins).
#include <benchmark/benchmark.h>

#include <array>

#include <opencv2/calib3d.hpp>

#include "docksight/pose/p3p.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "docksight/pose/pose_refinement.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/pose/watt_lsq_solver.hpp"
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
  uuv.leds[0].id = "nose";
  return uuv;
}

struct Scene final {
  core::CameraModel camera{696, 520, 348.0, 260.0, 956.0, 956.0};
  core::UuvModel uuv = fiveLedUuv();
  core::Pose truth;
  core::Pose previous;  // the previous frame's pose: the start Annex A is given
  core::SolverInput input;
  core::PoseObservations obs;
};

Scene makeScene(std::size_t leds) {
  Scene s;
  s.truth.position_m = core::Pose::positionFromSpherical(6.0, core::degToRad(4.0), core::degToRad(-2.0));
  s.truth.roll_rad = core::degToRad(5.4);
  s.truth.pitch_rad = core::degToRad(2.0);
  s.truth.yaw_rad = core::degToRad(160.0);
  s.previous = s.truth;
  s.previous.yaw_rad += core::degToRad(2.0);
  s.previous.roll_rad -= core::degToRad(1.0);
  s.previous.position_m *= 1.01;
  s.input.camera = &s.camera;
  s.input.uuv = &s.uuv;
  for (std::size_t i = 0; i < leds; ++i) {
    core::Correspondence c;
    c.led_index = i;
    c.pixel = *s.camera.project(s.truth.toCamera(s.uuv.leds[i].position_m));
    s.input.correspondences.push_back(c);
  }
  s.obs = core::preparePoseObservations(s.input).value();
  return s;
}

void wattLsqAnnexA(benchmark::State& state) {
  const Scene s = makeScene(static_cast<std::size_t>(state.range(0)));
  core::WattLsqSolver solver;
  const Eigen::Vector3d start(s.previous.roll_rad, s.previous.pitch_rad, s.previous.yaw_rad);
  int iterations = 0;
  for (auto _ : state) {
    // Per image: build B^T B and Xi, then Newton from the previous solution.
    (void)solver.setObservations(s.obs.normalised, s.obs.body_m);
    const core::WattLsqResult r = solver.solve(start);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.pose.position_m);
  }
  state.counters["iterations"] = iterations;
}

void refinement(benchmark::State& state) {
  const Scene s = makeScene(static_cast<std::size_t>(state.range(0)));
  int iterations = 0;
  for (auto _ : state) {
    const core::RefinementResult r = core::refinePose(s.camera, s.obs, s.previous);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.pose.position_m);
  }
  state.counters["iterations"] = iterations;
}

// The watt-lsq plugin as the pipeline runs it: made by the registry, its parameters at their
// metadata defaults but `refine`.
void wattLsqFullSolve(benchmark::State& state) {
  Scene s = makeScene(static_cast<std::size_t>(state.range(0)));
  s.input.prior = s.previous;
  core::PluginRegistry registry(core::PluginContext{});
  registry.loadDirectory(core::PluginRegistry::defaultPluginDirectory());
  auto solver = registry.createSolver("watt-lsq");
  if (!solver) {
    state.SkipWithError(solver.error().c_str());
    return;
  }
  const core::PluginInfo* info = registry.find(core::PluginKind::Solver, "watt-lsq");
  core::ParameterSet parameters = core::defaults(info->schema);
  parameters.set("refine", state.range(1) != 0);
  if (auto status = solver.value()->setParameters(parameters); !status) {
    state.SkipWithError(status.message().c_str());
    return;
  }
  for (auto _ : state) {
    auto r = solver.value()->solve(s.input);
    benchmark::DoNotOptimize(r);
  }
}

void openCvPnp(benchmark::State& state, int flag) {
  const Scene s = makeScene(static_cast<std::size_t>(state.range(0)));
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (std::size_t i = 0; i < s.obs.size(); ++i) {
    object.emplace_back(s.obs.body_m[i].x(), s.obs.body_m[i].y(), s.obs.body_m[i].z());
    image.emplace_back(s.obs.normalised[i].x(), s.obs.normalised[i].y());
  }
  const cv::Matx33d identity = cv::Matx33d::eye();
  // ITERATIVE needs a guess below six non-coplanar points: the previous pose, as watt-lsq gets.
  const Eigen::Matrix3d r_prev = s.previous.rotation();
  cv::Matx33d r_cv;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r_cv(i, j) = r_prev((i + 1) % 3, j);  // ours -> OpenCV axes
  cv::Mat rvec0, tvec0 = (cv::Mat_<double>(3, 1) << s.previous.position_m.y(), s.previous.position_m.z(),
                          s.previous.position_m.x());
  cv::Rodrigues(r_cv, rvec0);
  const bool guess = flag == cv::SOLVEPNP_ITERATIVE;
  for (auto _ : state) {
    cv::Mat rvec = rvec0.clone(), tvec = tvec0.clone();
    const bool ok = cv::solvePnP(object, image, identity, cv::noArray(), rvec, tvec, guess, flag);
    benchmark::DoNotOptimize(ok);
  }
}

// The three LEDs of group `group` (nose with two fins, or three fins) seen exactly.
struct P3PInput final {
  std::array<Eigen::Vector2d, 3> normalised;
  std::array<Eigen::Vector3d, 3> body_m;
};

P3PInput makeP3PInput(std::int64_t group) {
  const Scene s = makeScene(5);
  static constexpr std::size_t kGroups[2][3] = {{0, 2, 3}, {1, 2, 3}};
  P3PInput in;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t led = kGroups[group][i];
    in.normalised[i] = s.obs.normalised[led];
    in.body_m[i] = s.obs.body_m[led];
  }
  return in;
}

void p3pVector(benchmark::State& state) {
  const P3PInput in = makeP3PInput(state.range(0));
  std::size_t count = 0;
  for (auto _ : state) {
    const std::vector<core::Pose> poses = core::enumerateP3P(in.normalised, in.body_m);
    count = poses.size();
    benchmark::DoNotOptimize(poses.data());
  }
  state.counters["solutions"] = static_cast<double>(count);
}

void p3pArray(benchmark::State& state) {
  const P3PInput in = makeP3PInput(state.range(0));
  std::array<core::Pose, 4> poses;
  std::size_t count = 0;
  for (auto _ : state) {
    count = core::enumerateP3P(in.normalised, in.body_m, poses);
    benchmark::DoNotOptimize(poses.data());
  }
  state.counters["solutions"] = static_cast<double>(count);
}

void openCvP3P(benchmark::State& state, int flag) {
  const P3PInput in = makeP3PInput(state.range(0));
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (std::size_t i = 0; i < 3; ++i) {
    object.emplace_back(in.body_m[i].x(), in.body_m[i].y(), in.body_m[i].z());
    image.emplace_back(in.normalised[i].x(), in.normalised[i].y());
  }
  const cv::Matx33d identity = cv::Matx33d::eye();
  std::size_t count = 0;
  for (auto _ : state) {
    // As a caller must: the points in vectors, the solutions as rotation vectors.
    std::vector<cv::Mat> rvecs, tvecs;
    count = static_cast<std::size_t>(cv::solveP3P(object, image, identity, cv::noArray(), rvecs, tvecs, flag));
    benchmark::DoNotOptimize(rvecs.data());
  }
  state.counters["solutions"] = static_cast<double>(count);
}

}  // namespace

BENCHMARK(p3pVector)->Arg(0)->Arg(1)->ArgName("group");
BENCHMARK(p3pArray)->Arg(0)->Arg(1)->ArgName("group");
BENCHMARK_CAPTURE(openCvP3P, ap3p, cv::SOLVEPNP_AP3P)->Arg(0)->Arg(1)->ArgName("group");
BENCHMARK_CAPTURE(openCvP3P, p3p, cv::SOLVEPNP_P3P)->Arg(0)->Arg(1)->ArgName("group");
BENCHMARK(wattLsqAnnexA)->Arg(3)->Arg(4)->Arg(5)->Unit(benchmark::kMicrosecond);
BENCHMARK(refinement)->Arg(3)->Arg(4)->Arg(5)->Unit(benchmark::kMicrosecond);
BENCHMARK(wattLsqFullSolve)->ArgsProduct({{3, 4, 5}, {0, 1}})->ArgNames({"leds", "refine"})->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(openCvPnp, sqpnp, cv::SOLVEPNP_SQPNP)->Arg(3)->Arg(4)->Arg(5)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(openCvPnp, epnp, cv::SOLVEPNP_EPNP)->Arg(4)->Arg(5)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(openCvPnp, iterative, cv::SOLVEPNP_ITERATIVE)->Arg(4)->Arg(5)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
