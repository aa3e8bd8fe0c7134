// docksight-cli simulate --scenario docking|docking-5ma|barge|static|pool|pool-white|pool-green|ring --out DIR [--seed N]
//                        [--frames N] [--exposure auto|operator|controller|truth] [--exposure-us E]
//                        [--exposure-schedule FILE] [--settle-frames N] [--controller-config FILE]
//                        [--gain-db G] [--depth-m D] [--camera FILE] [--uuv FILE] [--force]
//                        [--error-budget NAME|FILE [--world-seed N]]
//                        [--motion-blur] [--fixed-pattern-noise PRNU,DSNU_E] [--hot-pixels F[,E_PER_S]]
//                        [--edge-psf-growth G] [--camera-seed N] [--clutter-structures]
// Exposure: by default the trial operator's (barge, static) or the tracker's controller (closed
// loop, as on the camera); a fixed value, an operator's schedule, or the true pose's oracle
// exposure only when asked.
// docksight-cli simulate --rig rig.json --scenario NAME --out DIR ...: every camera of a rig into DIR/<name>/.
// docksight-cli simulate --scenario checkerboard --pattern 9x6 --square-mm 40 --out DIR ...
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <tuple>

#include <QCommandLineParser>

#include "commands.hpp"
#include "controller_exposure.hpp"
#include "docksight/config.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/simulator/error_budget.hpp"
#include "docksight/simulator/simulation_run.hpp"
#include "docksight/simulator/simulator.hpp"
#include "docksight/stop_signals.hpp"
#include "simulate_image_effects.hpp"
#include "simulate_checkerboard.hpp"
#include "simulate_cover.hpp"
#include "simulate_rig.hpp"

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

// --flashing off|on-off|bright-dim and --flash-dim: how the LEDs show their flash codes.
bool parseFlashing(const QCommandLineParser& parser, core::ScenarioOptions& options) {
  const QString mode = parser.value("flashing");
  if (mode != "off" && mode != "on-off" && mode != "bright-dim") {
    std::fprintf(stderr, "simulate: --flashing must be off, on-off or bright-dim, not '%s'\n", qPrintable(mode));
    return false;
  }
  bool ok = false;
  const double dim = parser.value("flash-dim").toDouble(&ok);
  if (!ok || !(dim >= 0.05 && dim <= 0.9)) {
    std::fprintf(stderr, "simulate: --flash-dim must be a number from 0.05 to 0.9, not '%s'\n",
                 qPrintable(parser.value("flash-dim")));
    return false;
  }
  if (parser.isSet("flash-dim") && mode != "bright-dim") {
    std::fputs("simulate: --flash-dim applies to --flashing bright-dim only\n", stderr);
    return false;
  }
  if (mode == "off") return true;
  options.flashing = true;
  options.flash_dim_fraction = mode == "bright-dim" ? dim : 0.0;
  return true;
}

}  // namespace

int runSimulateCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Render a simulator scenario into a sequence directory with truth.csv.");
  parser.addHelpOption();
  parser.addOption({"scenario", "docking, docking-5ma, barge, static, pool, pool-white, pool-green, ring or checkerboard.", "name",
                    "docking"});
  parser.addOption({"out", "Output sequence directory: new, or empty (a directory holding a sequence is never written).",
                    "dir"});
  parser.addOption({"force", "Write into --out even if it holds other files (never over a sequence)."});
  parser.addOption({"seed", "Seed of noise and motion (default 1).", "n", "1"});
  parser.addOption({"frames", "Number of frames (default: the scenario's own length).", "n", "0"});
  parser.addOption({"exposure",
                    "How each frame's exposure is set: auto (default: operator for a scenario with a trial operator, "
                    "barge and static; controller otherwise), operator (per test setting, the exposure that suits a "
                    "nominal nose-on view at the setting's range and depth, held over its poses), controller (the "
                    "tracker's exposure controller runs on every rendered frame and sets the next one's, as on the "
                    "camera) or truth (picked from each frame's true pose: an oracle no camera has; for comparisons).",
                    "mode", "auto"});
  parser.addOption({"clutter-structures",
                    "Bright structures behind the LEDs: a lit white dock interior with the LEDs' reflections, tiled "
                    "pool walls and floor (the pool scenarios have them already)."});
  parser.addOption({"exposure-us", "Fixed exposure in microseconds for every frame (replaces --exposure).", "us"});
  parser.addOption({"exposure-schedule",
                    "An operator's exposure schedule, CSV 'from_frame,exposure_us' (replaces --exposure).", "file"});
  parser.addOption({"settle-frames",
                    "Controller exposure, scenarios that hold poses (barge, static): frames taken at each new pose "
                    "before the first recorded one, so the exposure settles (default 10).",
                    "n", "10"});
  parser.addOption({"controller-config",
                    "Configuration whose tracker sets the exposure (default: the default configuration).", "file"});
  parser.addOption({"gain-db", "Gain in dB (default 0).", "db", "0"});
  parser.addOption({"depth-m", "Camera depth in metres (default: the scenario's own).", "m"});
  parser.addOption({"range-m", "static: the range the UUV is held at, 0.5-100 m (default 11).", "m"});
  parser.addOption({"distractors",
                    "Stray lights in view, 0-50: other lamps (a third to three times as intense as an LED) and, every "
                    "other one, a dimmer, broader reflection, each drifting its own way 2-15 m in front of the camera "
                    "(default 0; placed by --seed).",
                    "n", "0"});
  parser.addOption({"flashing",
                    "LEDs show their flash codes (uuv.json 'flash_code'), one bit per frame: on-off (a '0' bit is "
                    "dark) or bright-dim (a '0' bit is dimmed to --flash-dim of the light, every LED stays visible); "
                    "default off.",
                    "mode", "off"});
  parser.addOption({"flash-dim", "Bright-dim flashing: a '0' bit's share of the light, 0.05-0.9 (default 0.3).", "fraction",
                    "0.3"});
  parser.addOption({"fish", "Fish or jellyfish drifting through the view, 0-1000 (default 0; placed by --seed).", "n", "0"});
  parser.addOption({"camera", "camera.json (default: the default configuration's default_models.camera).", "file"});
  parser.addOption({"uuv", "uuv.json (default: the default configuration's default_models.uuv).", "file"});
  parser.addOption({"error-budget",
                    "Render a true world drawn from this error budget (none, report-2018, careful, or a budget "
                    "file); camera.json and uuv.json stay the believed models, truth-camera.json and "
                    "truth-uuv.json are what was rendered.",
                    "name|file"});
  parser.addOption({"rig",
                    "rig.json: render every camera of the rig at the same instants (one true pose in the rig's "
                    "common frame, each camera's own mount and noise) into DIR/<camera name>/, one sequence each, "
                    "and copy the rig to DIR/rig.json.",
                    "file"});
  parser.addOption({"world-seed", "Seed of the error budget's true world (default 1; independent of --seed).", "n", "1"});
  addCoverOption(parser);
  addImageEffectsOptions(parser);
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
  options.world_seed = parser.value("world-seed").toULongLong(&ok);
  if (!ok) {
    std::fprintf(stderr, "simulate: --world-seed needs a non-negative integer, got '%s'\n",
                 qPrintable(parser.value("world-seed")));
    return 2;
  }
  if (parser.isSet("world-seed") && !parser.isSet("error-budget")) {
    std::fputs("simulate: --world-seed needs --error-budget (without one the world is the models given)\n", stderr);
    return 2;
  }
  double exposure_us = 0.0, depth_m = 0.0, range_m = 0.0;
  if (!parseNumber(parser, "exposure-us", exposure_us) || !parseNumber(parser, "gain-db", options.gain_db) ||
      !parseNumber(parser, "depth-m", depth_m) || !parseNumber(parser, "range-m", range_m)) {
    return 2;
  }
  if (parser.isSet("exposure-us")) options.exposure_us = exposure_us;
  const QString exposure_mode = parser.value("exposure");
  if (exposure_mode != "auto" && exposure_mode != "operator" && exposure_mode != "controller" &&
      exposure_mode != "truth") {
    std::fprintf(stderr, "simulate: --exposure must be auto, operator, controller or truth, got '%s'\n",
                 qPrintable(exposure_mode));
    return 2;
  }
  if (parser.isSet("exposure-us") && parser.isSet("exposure-schedule")) {
    std::fputs("simulate: --exposure-us and --exposure-schedule exclude each other\n", stderr);
    return 2;
  }
  if (parser.isSet("exposure") && (parser.isSet("exposure-us") || parser.isSet("exposure-schedule"))) {
    std::fputs("simulate: --exposure excludes --exposure-us and --exposure-schedule (they fix the exposure)\n", stderr);
    return 2;
  }
  options.settle_frames = parser.value("settle-frames").toInt(&ok);
  if (!ok || options.settle_frames < 0 || options.settle_frames > 1000) {
    std::fprintf(stderr, "simulate: --settle-frames must be a whole number from 0 to 1000, got '%s'\n",
                 qPrintable(parser.value("settle-frames")));
    return 2;
  }
  if (parser.isSet("exposure-schedule")) {
    auto schedule = core::ExposureSchedule::load(parser.value("exposure-schedule").toStdString(),
                                                 core::SceneRenderer::kMinExposure_us,
                                                 core::SceneRenderer::kMaxExposure_us);
    if (!schedule) {
      std::fprintf(stderr, "simulate: %s\n", schedule.error().c_str());
      return 2;
    }
    options.exposure_schedule = std::move(schedule).value();
  }
  if (parser.isSet("depth-m")) options.scenario_options.depth_m = depth_m;
  if (parser.isSet("range-m")) {
    if (options.scenario != "static") {
      std::fputs("simulate: --range-m applies to the static scenario only\n", stderr);
      return 2;
    }
    if (!(range_m >= 0.5 && range_m <= 100.0)) {
      std::fprintf(stderr, "simulate: --range-m must be from 0.5 to 100 m, not %g\n", range_m);
      return 2;
    }
    options.scenario_options.range_m = range_m;
  }
  for (const auto& [name, count, most] : {std::tuple{"distractors", &options.scenario_options.stray_light_count, 50},
                                          std::tuple{"fish", &options.scenario_options.distractor_count, 1000}}) {
    *count = parser.value(name).toInt(&ok);
    if (!ok || *count < 0 || *count > most) {
      std::fprintf(stderr, "simulate: --%s must be a whole number from 0 to %d, not '%s'\n", name, most,
                   qPrintable(parser.value(name)));
      return 2;
    }
  }
  if (parser.isSet("clutter-structures")) options.scenario_options.clutter_structures = true;
  if (!parseFlashing(parser, options.scenario_options)) return 2;
  if (!parseImageEffectsOptions(parser, options.image_effects)) return 2;
  CoverOptions covers;
  if (!parseCoverOptions(parser, covers)) return 2;
  if (!covers.unnamed.empty() && parser.isSet("rig")) {
    std::fputs("simulate: with --rig each --cover names its camera (CAMERA:FROM-TO)\n", stderr);
    return 2;
  }
  if (!covers.by_camera.empty() && !parser.isSet("rig")) {
    std::fputs("simulate: --cover CAMERA:FROM-TO names a rig camera; give --rig, or FROM-TO alone\n", stderr);
    return 2;
  }
  if ((!covers.unnamed.empty() || !covers.by_camera.empty()) && options.scenario == kCheckerboardScenario) {
    std::fputs("simulate: --cover does not apply to the checkerboard scenario\n", stderr);
    return 2;
  }
  options.lens_covered = covers.unnamed;
  if (parser.isSet("rig")) {
    for (const char* excluded : {"camera", "error-budget"}) {
      if (!parser.isSet(excluded)) continue;
      std::fprintf(stderr, "simulate: --rig excludes --%s (the rig names each camera's model)\n", excluded);
      return 2;
    }
    if (options.scenario == kCheckerboardScenario) {
      std::fputs("simulate: --rig does not apply to the checkerboard scenario\n", stderr);
      return 2;
    }
    return runRigSimulate(options, parser.value("rig").toStdString(), parser.value("uuv").toStdString(),
                          exposure_mode.toStdString(), parser.value("controller-config").toStdString(),
                          covers.by_camera);
  }

  // The models the default configuration names, unless the options name others.
  auto defaults = core::loadDefaultConfiguration();
  if (!defaults) {
    std::fprintf(stderr, "simulate: the default configuration: %s\n", defaults.error().c_str());
    return 1;
  }
  // A scenario with its own models (pool: its colour camera and dock) uses them by default.
  std::string default_camera = defaults->default_camera_path, default_uuv = defaults->default_uuv_path;
  if (const auto own = core::scenarioModels(options.scenario)) {
    const std::filesystem::path resources = std::filesystem::path(core::defaultConfigurationPath()).parent_path().parent_path();
    default_camera = (resources / own->camera).string();
    default_uuv = (resources / own->uuv).string();
  }
  const std::string camera_path = parser.isSet("camera") ? parser.value("camera").toStdString() : default_camera;
  const std::string uuv_path = parser.isSet("uuv") ? parser.value("uuv").toStdString() : default_uuv;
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
  if (core::Status exposure = chooseExposureSource(options, exposure_mode.toStdString(),
                                             parser.value("controller-config").toStdString(), camera_path, uuv_path);
      !exposure) {
    std::fprintf(stderr, "simulate: %s\n", exposure.message().c_str());
    return 1;
  }
  if (parser.isSet("error-budget")) {
    options.error_budget_source = parser.value("error-budget").toStdString();
    auto budget = core::loadErrorBudget(options.error_budget_source);
    if (!budget) {
      std::fprintf(stderr, "simulate: %s\n", budget.error().c_str());
      return 1;
    }
    options.error_budget = std::move(budget).value();
  }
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
