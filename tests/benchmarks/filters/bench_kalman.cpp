// Microseconds per Kalman filter update (plugins/filters/kalman): one predict, gate and
// correct with a 6x6 solver covariance, at 10 Hz on a noisy nose-on approach; and one
// predict-only update (a frame without a pose). The poses are drawn before timing, from a
// fixed seed, along a range that swings smoothly between 6 and 10 m over one cycle of them, so
// that cycling them keeps the filter tracking.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "docksight/units.hpp"
#include "kalman_filter.hpp"

using namespace docksight;

namespace {

constexpr std::int64_t kFramePeriod_ns = 100'000'000;

std::vector<core::PoseSolution> noisyApproach(std::size_t frames) {
  std::mt19937_64 rng(20180155u);
  std::normal_distribution<double> normal(0.0, 1.0);
  core::Matrix6d covariance = core::Matrix6d::Identity() * 1e-4;
  covariance.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * core::degToRad(1.0) * core::degToRad(1.0);
  covariance(0, 5) = covariance(5, 0) = 1e-5;
  std::vector<core::PoseSolution> poses;
  for (std::size_t i = 0; i < frames; ++i) {
    const double phase = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(frames);
    core::PoseSolution s;
    s.valid = true;
    s.pose.position_m = Eigen::Vector3d(8.0 + 2.0 * std::cos(phase), 0.3, -0.1) + 0.01 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    s.pose.roll_rad = core::degToRad(5.4 + normal(rng));
    s.pose.pitch_rad = core::degToRad(normal(rng));
    s.pose.yaw_rad = core::wrapAngle(core::degToRad(180.0 + normal(rng)));
    s.covariance = covariance;
    poses.push_back(s);
  }
  return poses;
}

void BM_KalmanUpdate(benchmark::State& state) {
  const auto poses = noisyApproach(1024);
  plugins::kalman::KalmanPoseFilter filter;
  std::int64_t t_ns = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    t_ns += kFramePeriod_ns;
    const std::optional<core::PoseSolution>& pose = poses[i];
    benchmark::DoNotOptimize(filter.update(t_ns, pose));
    i = (i + 1) % poses.size();
  }
  state.counters["rejected"] = static_cast<double>(filter.rejectedCount());
}
BENCHMARK(BM_KalmanUpdate)->Unit(benchmark::kMicrosecond);

void BM_KalmanPredictOnly(benchmark::State& state) {
  plugins::kalman::KalmanPoseFilter filter;
  std::int64_t t_ns = 0;
  filter.update(t_ns, noisyApproach(8).front());
  const std::optional<core::PoseSolution> none;
  for (auto _ : state) {
    // Past max_coast_s the estimate is marked not valid; the prediction costs the same.
    t_ns += kFramePeriod_ns;
    benchmark::DoNotOptimize(filter.update(t_ns, none));
  }
}
BENCHMARK(BM_KalmanPredictOnly)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
