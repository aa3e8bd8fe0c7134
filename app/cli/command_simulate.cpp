// docksight-cli simulate --scenario docking|docking-5ma|barge|static --out DIR [--seed N]
//                        [--frames N] [--exposure-us E] [--gain-db G] [--depth-m D]
//                        [--camera FILE] [--uuv FILE] [--force]
// docksight-cli simulate --scenario checkerboard --pattern 9x6 --square-mm 40 --out DIR ...
#include <cmath>
#include <cstdio>

#include <QCommandLineParser>

#include "commands.hpp"
#include "docksight/config.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/simulator/simulation_run.hpp"
#include "docksight/stop_signals.hpp"
#include "simulate_checkerboard.hpp"

namespace docksight::cli {

namespace {

bool parseNumber(const QCommandLineParser& parser, const QString& name, double& value) {
  if (!parser.isSet(name)) return true;
  bool ok = false;
  value = parser.value(name).toDouble(&ok);
  ok = ok && std::isfinite(value);
  if (!ok) std::fprintf(stderr, "simulate: --%s needs a number, got '%s'\n", qPrintable(name), qPrintable(parser.value(name)));
  return ok;
}

}  // namespace

int runSimulateCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Render a simulator scenario into a sequence directory with truth.csv.");
  parser.addHelpOption();
  parser.addOption({"scenario", "docking, docking-5ma, barge, static or checkerboard.", "name", "docking"});
  parser.addOption({"out", "Output sequence directory: new, or empty (a directory holding a sequence is never written).",
                    "dir"});
  parser.addOption({"force", "Write into --out even if it holds other files (never over a sequence)."});
  parser.addOption({"seed", "Seed of noise and motion (default 1).", "n", "1"});
  parser.addOption({"frames", "Number of frames (default: the scenario's own length).", "n", "0"});
  parser.addOption({"exposure-us", "Fixed exposure in microseconds (default: per-frame automatic).", "us"});
  parser.addOption({"gain-db", "Gain in dB (default 0).", "db", "0"});
  parser.addOption({"depth-m", "Camera depth in metres (default: the scenario's own).", "m"});
  parser.addOption({"camera", "camera.json (default: the default configuration's default_models.camera).", "file"});
  parser.addOption({"uuv", "uuv.json (default: the default configuration's default_models.uuv).", "file"});
  addCheckerboardOptions(parser);
  parser.process(arguments);

  if (!parser.isSet("out")) {
    std::fputs("simulate: --out DIR is required\n", stderr);
    return 2;
  }
  core::SimulationRunOptions options;
  options.scenario = parser.value("scenario").toStdString();
  if (options.scenario != kCheckerboardScenario)
    if (const int refused = refuseCheckerboardOptions(parser); refused >= 0) return refused;
  options.out_directory = parser.value("out").toStdString();
  options.into_non_empty_directory = parser.isSet("force");
  bool ok = false;
  options.scenario_options.seed = parser.value("seed").toULongLong(&ok);
  if (!ok) {
    std::fprintf(stderr, "simulate: --seed needs a non-negative integer, got '%s'\n", qPrintable(parser.value("seed")));
    return 2;
  }
  options.scenario_options.frames = parser.value("frames").toULongLong(&ok);
  if (!ok) {
    std::fprintf(stderr, "simulate: --frames needs a non-negative integer, got '%s'\n", qPrintable(parser.value("frames")));
    return 2;
  }
  double exposure_us = 0.0, depth_m = 0.0;
  if (!parseNumber(parser, "exposure-us", exposure_us) || !parseNumber(parser, "gain-db", options.gain_db) ||
      !parseNumber(parser, "depth-m", depth_m)) {
    return 2;
  }
  if (parser.isSet("exposure-us")) options.exposure_us = exposure_us;
  if (parser.isSet("depth-m")) options.scenario_options.depth_m = depth_m;

  // The models the default configuration names, unless the options name others.
  auto defaults = core::loadDefaultConfiguration();
  if (!defaults) {
    std::fprintf(stderr, "simulate: the default configuration: %s\n", defaults.error().c_str());
    return 1;
  }
  const std::string camera_path =
      parser.isSet("camera") ? parser.value("camera").toStdString() : defaults->default_camera_path;
  const std::string uuv_path = parser.isSet("uuv") ? parser.value("uuv").toStdString() : defaults->default_uuv_path;
  if (camera_path.empty() || uuv_path.empty()) {
    std::fputs("simulate: give --camera and --uuv (the default configuration names no default models)\n", stderr);
    return 2;
  }
  auto camera = core::loadCameraModel(camera_path);
  if (!camera) {
    std::fprintf(stderr, "simulate: %s\n", camera.error().c_str());
    return 1;
  }
  auto uuv = core::loadUuvModel(uuv_path);
  if (!uuv) {
    std::fprintf(stderr, "simulate: %s\n", uuv.error().c_str());
    return 1;
  }
  if (options.scenario == kCheckerboardScenario) return runCheckerboardSimulate(parser, options, camera.value(), uuv.value());
  core::installStopSignals();  // a stop keeps the frames written so far as a whole sequence
  auto summary = core::runSimulation(options, camera.value(), uuv.value(), [](std::size_t done, std::size_t total) {
    if (done % 100 == 0 || done == total) std::fprintf(stderr, "\rsimulate: %zu / %zu frames", done, total);
    if (done == total) std::fputc('\n', stderr);
    return !core::stopRequested();
  });
  if (!summary) {
    std::fprintf(stderr, "simulate: %s\n", summary.error().c_str());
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
