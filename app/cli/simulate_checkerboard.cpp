#include "simulate_checkerboard.hpp"

#include <cmath>
#include <cstdio>

#include "docksight/simulator/checkerboard_run.hpp"
#include "docksight/stop_signals.hpp"

namespace docksight::cli {

void addCheckerboardOptions(QCommandLineParser& parser) {
  parser.addOption({"pattern", "checkerboard: inner corners, COLUMNSxROWS (default 9x6).", "CxR", "9x6"});
  parser.addOption({"square-mm", "checkerboard: side of a square in millimetres (default 40).", "mm", "40"});
}

int refuseCheckerboardOptions(const QCommandLineParser& parser) {
  for (const char* name : {"pattern", "square-mm"})
    if (parser.isSet(name)) {
      std::fprintf(stderr, "simulate: --%s applies only to --scenario %s\n", name, kCheckerboardScenario);
      return 2;
    }
  return -1;
}

int runCheckerboardSimulate(const QCommandLineParser& parser, const core::SimulationRunOptions& options,
                            const core::CameraModel& camera, const core::UuvModel& uuv) {
  bool ok = false;
  const double square_mm = parser.value("square-mm").toDouble(&ok);
  if (!ok || !std::isfinite(square_mm)) {
    std::fprintf(stderr, "simulate: --square-mm needs a number, got '%s'\n", qPrintable(parser.value("square-mm")));
    return 2;
  }
  auto pattern = core::checkerboardPatternFrom(parser.value("pattern").toStdString(), square_mm);
  if (!pattern) {
    std::fprintf(stderr, "simulate: %s\n", pattern.error().c_str());
    return 2;
  }
  core::CheckerboardRunOptions run;
  run.pattern = pattern.value();
  run.out_directory = options.out_directory;
  run.seed = options.scenario_options.seed;
  run.frames = options.scenario_options.frames;
  run.exposure_us = options.exposure_us;
  run.gain_db = options.gain_db;
  run.depth_m = options.scenario_options.depth_m;
  run.into_non_empty_directory = options.into_non_empty_directory;
  core::installStopSignals();  // a stop keeps the frames written so far as a whole sequence
  auto summary = core::runCheckerboardSimulation(run, camera, uuv, [](std::size_t done, std::size_t total) {
    std::fprintf(stderr, "\rsimulate: %zu / %zu frames", done, total);
    if (done == total) std::fputc('\n', stderr);
    return !core::stopRequested();
  });
  if (!summary) {
    std::fprintf(stderr, "\nsimulate: %s\n", summary.error().c_str());
    return 1;
  }
  std::printf("%zu frames written to %s\n", summary->frames_written, summary->directory.c_str());
  if (core::stopRequested()) {
    std::fprintf(stderr, "\nsimulate: stopped by a signal; the sequence holds the frames written\n");
    return core::stopExitCode();
  }
  return 0;
}

}  // namespace docksight::cli
