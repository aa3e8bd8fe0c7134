// Docking-study throughput:
//   BM_SmokeTrial     one trial of resources/studies/smoke.json after another, in process:
//                     trials per hour per core (a trial runs on one core);
//   BM_LocalRunner/N  the whole smoke plan with `docksight-cli study --workers N` into a fresh
//                     directory: trials per minute; after both, the speed-up of 2 workers over 1
//                     and its share of the ideal (target: at least 90 % on two cores).
#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QProcess>
#include <QTemporaryDir>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <map>

#include "docksight/plugin_registry.hpp"
#include "docksight/study/study_plan.hpp"
#include "docksight/study/study_trial.hpp"

namespace {

const std::string kSmokePlan = DOCKSIGHT_RESOURCE_DIR "/studies/smoke.json";
std::map<int, double> g_runner_seconds;  // workers -> wall time of the smoke plan

void BM_SmokeTrial(benchmark::State& state) {
  auto plan = docksight::core::loadStudyPlan(kSmokePlan);
  if (!plan) {
    state.SkipWithError(plan.error().c_str());
    return;
  }
  auto registry = docksight::core::loadInstalledPlugins();
  std::size_t next = 0;
  std::size_t frames = 0;
  const std::clock_t cpu_started = std::clock();
  for (auto _ : state) {
    const auto& trial = plan->trials[next++ % plan->trials.size()];
    auto summary = docksight::core::runStudyTrial(*registry, plan.value(), trial);
    if (!summary) {
      state.SkipWithError(summary.error().c_str());
      return;
    }
    frames += static_cast<std::size_t>(summary->value("result").toObject().value("frames").toInt());
  }
  // Per hour of wall time on a core this process shares with whatever else runs, and per hour
  // of its own CPU time (what an idle core would give).
  const double cpu_s = static_cast<double>(std::clock() - cpu_started) / CLOCKS_PER_SEC;
  state.counters["trials_per_hour_per_core"] =
      benchmark::Counter(3600.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["trials_per_cpu_hour"] = 3600.0 * static_cast<double>(state.iterations()) / cpu_s;
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SmokeTrial)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(12);

void BM_LocalRunner(benchmark::State& state) {
  const int workers = static_cast<int>(state.range(0));
  double seconds = 0.0;
  for (auto _ : state) {
    QTemporaryDir out;
    QProcess cli;
    const auto started = std::chrono::steady_clock::now();
    cli.start(DOCKSIGHT_BINARY_DIR "/bin/docksight-cli",
              {"study", "--plan", QString::fromStdString(kSmokePlan), "--out", out.path() + "/study", "--workers",
               QString::number(workers)});
    if (!cli.waitForFinished(600000) || cli.exitCode() != 0) {
      state.SkipWithError(("docksight-cli study failed: " + cli.readAllStandardError().toStdString()).c_str());
      return;
    }
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    state.SetIterationTime(seconds);
  }
  g_runner_seconds[workers] = seconds;
  auto plan = docksight::core::loadStudyPlan(kSmokePlan);
  const double trials = plan ? static_cast<double>(plan->trials.size()) : 0.0;
  state.counters["trials_per_minute"] = 60.0 * trials / seconds;
}
BENCHMARK(BM_LocalRunner)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (g_runner_seconds.count(1) && g_runner_seconds.count(2)) {
    const double speed_up = g_runner_seconds[1] / g_runner_seconds[2];
    std::printf("local runner on the smoke plan: 1 worker %.1f s, 2 workers %.1f s: speed-up %.2f = %.0f %% of ideal "
                "(meaningful on an otherwise idle machine only)\n",
                g_runner_seconds[1], g_runner_seconds[2], speed_up, 50.0 * speed_up);
  }
  return 0;
}
