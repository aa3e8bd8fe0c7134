// docksight-cli calibrate --input DIR [--input DIR2 ...] --camera-out camera.json
//                         [--fit focal,principal_point,distortion,port] [--fit-leds --uuv-out uuv.json]
// Fits the believed camera (and LED layout) to sequences with truth: the default configuration's
// detectors find the lights frame by frame (pipeline mode single_frame), the truth poses say where
// they are, and the fit (core/calibration) finds the model that puts them there.
#include <chrono>
#include <cmath>
#include <cstdio>

#include <QCommandLineParser>

#include "calibration_report.hpp"
#include "commands.hpp"
#include "docksight/calibration/calibration.hpp"
#include "docksight/cli_options.hpp"
#include "docksight/io/json_file.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/parameter_owners.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/stop_signals.hpp"
#include "output_paths.hpp"
#include "pipeline_setup.hpp"

namespace docksight::cli {

namespace {

struct CollectedSequences {
  std::vector<core::CalibrationFrame> frames;
  core::CameraModel camera;  // the believed models, the same in every input
  core::UuvModel uuv;
  std::size_t frames_without_truth = 0;
};

// The camera as a calibration compares two sequences' cameras: everything but its uncertainty.
QJsonObject comparableCamera(const core::CameraModel& camera) {
  QJsonObject json = core::cameraModelToJson(camera);
  json.remove("uncertainty");
  return json;
}

// Two UUV models are one LED layout for a calibration when they list the same LEDs at the same
// positions (names, colours and flash codes do not matter to the fit).
bool sameLayout(const core::UuvModel& a, const core::UuvModel& b) {
  if (a.leds.size() != b.leds.size()) return false;
  for (std::size_t i = 0; i < a.leds.size(); ++i)
    if (a.leds[i].id != b.leds[i].id || a.leds[i].position_m != b.leds[i].position_m) return false;
  return true;
}

// Runs the configuration's detectors (pipeline mode single_frame) on every input and keeps each
// frame's truth and detections. Errors name the input.
core::Result<CollectedSequences> collectSequences(const QCommandLineParser& parser, long long frame_limit) {
  CollectedSequences collected;
  const QStringList inputs = parser.values("input");
  auto registry = core::loadInstalledPlugins();
  for (qsizetype index = 0; index < inputs.size(); ++index) {
    const std::string input = inputs[index].toStdString();
    auto configuration = runConfigurationFrom(parser, *registry);
    if (!configuration) return configuration.status();
    // The shortcut set the last --input; each run reads its own.
    auto overrides = core::pipelineOverridesFrom(parser);
    if (!overrides) return overrides.status();
    auto source = core::sourceForInput(*registry, input, overrides->source);
    if (!source) return source.status();
    const core::PluginInfo* info = registry->find(core::PluginKind::Source, source.value());
    configuration->source = source.value();
    configuration->parameters[source.value()].insert(QString::fromStdString(info->hints.input_parameter),
                                                     QString::fromStdString(input));
    configuration->parameters[std::string(core::kPipelineOwner)].insert("mode", "single_frame");
    configuration->outputs.clear();  // a calibration sends no poses anywhere
    auto pipeline = core::Pipeline::create(*registry, configuration.value());
    if (!pipeline) return core::Status::error(input + ": " + pipeline.error());
    core::Pipeline& run = *pipeline.value();
    if (!run.sourceCapabilities().ground_truth)
      return core::Status::error(input + ": has no truth.csv (a calibration needs the true poses)");
    if (index == 0) {
      collected.camera = run.camera();
      collected.uuv = run.uuv();
    } else if (comparableCamera(run.camera()) != comparableCamera(collected.camera)) {
      return core::Status::error(input + ": its camera model differs from " + inputs[0].toStdString() +
                                 "'s; one calibration fits one camera (calibrate each camera on its own)");
    } else if (!sameLayout(run.uuv(), collected.uuv)) {
      return core::Status::error(input + ": its UUV model differs from " + inputs[0].toStdString() +
                                 "'s; one calibration fits one LED layout");
    }
    const double min_certainty =
        run.valuesOf(std::string(core::kPipelineOwner)).getDouble("single_frame_min_certainty", 0.0);
    if (auto s = run.start(); !s) return core::Status::error(input + ": " + s.message());
    long long processed = 0;
    while ((frame_limit == 0 || processed < frame_limit) && !core::stopRequested()) {
      auto result = run.step();
      if (!result) {
        if (result.status().code() == core::StatusCode::EndOfStream) break;
        run.stop();
        return core::Status::error(input + ": " + result.error());
      }
      if (!result->frame_problem.empty()) {
        run.stop();
        return core::Status::error(input + ": frame " + std::to_string(result->sequence) + ": " +
                                   result->frame_problem);
      }
      if (!result->frame) continue;
      ++processed;
      auto frame = core::calibrationFrameFrom(result.value(), static_cast<std::size_t>(index), min_certainty);
      if (frame) collected.frames.push_back(std::move(frame).value());
      else ++collected.frames_without_truth;
    }
    run.stop();
  }
  return collected;
}

bool parsePositive(const QCommandLineParser& parser, const char* name, double& value) {
  bool ok = false;
  value = parser.value(name).toDouble(&ok);
  if (ok && std::isfinite(value) && value > 0.0) return true;
  std::fprintf(stderr, "calibrate: --%s must be a positive number, not '%s'\n", name, qPrintable(parser.value(name)));
  return false;
}

}  // namespace

int runCalibrateCommand(const QStringList& arguments) {
  // The checkerboard calibration has options of its own (command_calibrate_checkerboard.cpp); its
  // board options alone also go there, so that a forgotten --checkerboard is named as such.
  for (const QString& argument : arguments)
    for (const char* own : {"--checkerboard", "--pattern", "--square-mm"})
      if (argument == own || argument.startsWith(QString(own) + "=")) return runCheckerboardCalibrationCommand(arguments);
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Fit the camera model (and the LED positions) to sequences with truth.csv: the detections are paired with\n"
      "the LEDs projected at the true poses, and the chosen parameters are fitted by least squares over every frame.\n"
      "focal fits the calibration constant (fx and fy scaled together).");
  parser.addHelpOption();
  addPipelineRunOptions(parser);
  parser.addOption({"camera-out", "Write the calibrated camera.json (with its uncertainty) here.", "file"});
  parser.addOption({"fit", "What to fit: focal, principal_point, distortion (k1, k2), port (comma-separated).", "names",
                    "focal,principal_point"});
  parser.addOption({"fit-leds", "Fit each observed LED's body position too (needs --uuv-out)."});
  parser.addOption({"uuv-out", "Write the calibrated uuv.json (with position_sigma_m) here.", "file"});
  parser.addOption({"gate-px", "Pair an LED with a detection within this many pixels of its prediction.", "px", "12"});
  parser.addOption({"reject-sigma", "Drop observations whose residual exceeds this many standard deviations.", "k",
                    "4"});
  parser.addOption({"json", "Write the fitted values, uncertainties and residuals as JSON to this file.", "file"});
  parser.process(arguments);

  if (!parser.isSet("input")) {
    std::fputs("calibrate: --input DIR (a sequence directory with truth.csv, repeatable) is required\n", stderr);
    return 2;
  }
  if (!parser.isSet("camera-out")) {
    std::fputs("calibrate: --camera-out FILE is required\n", stderr);
    return 2;
  }
  if (parser.isSet("fit-leds") != parser.isSet("uuv-out")) {
    std::fputs("calibrate: --fit-leds and --uuv-out go together (the fitted LED positions are written there)\n", stderr);
    return 2;
  }
  if (parser.isSet("detections-out")) {
    std::fputs("calibrate: --detections-out is not supported (run process --single-frame for the detections)\n", stderr);
    return 2;
  }
  auto selection = core::calibrationSelectionFrom(parser.value("fit").toStdString(), parser.isSet("fit-leds"));
  if (!selection) {
    std::fprintf(stderr, "calibrate: %s\n", selection.error().c_str());
    return 2;
  }
  core::CalibrationOptions options;
  options.selection = selection.value();
  if (!parsePositive(parser, "gate-px", options.gate_px) || !parsePositive(parser, "reject-sigma", options.fit.reject_sigma))
    return 2;
  const auto limit = frameLimit(parser);
  if (!limit) {
    std::fprintf(stderr, "calibrate: %s\n", limit.error().c_str());
    return 2;
  }
  std::vector<NamedPath> outputs{{"--camera-out", parser.value("camera-out").toStdString()}};
  if (parser.isSet("uuv-out")) outputs.push_back({"--uuv-out", parser.value("uuv-out").toStdString()});
  if (parser.isSet("json")) outputs.push_back({"--json", parser.value("json").toStdString()});
  std::vector<NamedPath> input_directories;
  for (const QString& input : parser.values("input")) input_directories.push_back({"--input", input.toStdString()});
  std::vector<NamedPath> input_files;
  if (parser.isSet("config")) input_files.push_back({"--config", parser.value("config").toStdString()});
  if (auto s = checkOutputPaths(outputs, input_files, input_directories); !s) {
    std::fprintf(stderr, "calibrate: %s\n", s.message().c_str());
    return 2;
  }

  core::installStopSignals();
  const auto started = std::chrono::steady_clock::now();
  auto collected = collectSequences(parser, limit.value());
  if (!collected) {
    std::fprintf(stderr, "calibrate: %s\n", collected.error().c_str());
    return 1;
  }
  if (core::stopRequested()) {
    std::fputs("calibrate: stopped by a signal before the fit; nothing written\n", stderr);
    return core::stopExitCode();
  }
  const auto detected = std::chrono::steady_clock::now();
  auto result = core::calibrate(collected->frames, collected->camera, collected->uuv, options);
  if (!result) {
    std::fprintf(stderr, "calibrate: %s\n", result.error().c_str());
    return 1;
  }
  const auto fitted = std::chrono::steady_clock::now();
  CalibrationTiming timing{std::chrono::duration<double>(detected - started).count(),
                           std::chrono::duration<double>(fitted - detected).count()};
  const CalibrationInputs inputs{parser.values("input"), collected->frames.size(), collected->frames_without_truth,
                                 options.selection};
  printCalibrationReport(inputs, collected->camera, collected->uuv, result.value(), timing);
  printTruthDifferences(parser.values("input"), collected->camera, collected->uuv, result.value());

  // Written atomically, then read back: a file the loaders would refuse is an error now, not at
  // the next run.
  const std::string camera_out = parser.value("camera-out").toStdString();
  if (auto s = core::saveCameraModel(camera_out, result->fit.camera); !s) {
    std::fprintf(stderr, "calibrate: %s\n", s.message().c_str());
    return 1;
  }
  if (auto back = core::loadCameraModel(camera_out); !back) {
    std::fprintf(stderr, "calibrate: the written camera does not load back: %s\n", back.error().c_str());
    return 1;
  }
  std::printf("Wrote %s\n", camera_out.c_str());
  if (parser.isSet("uuv-out")) {
    const std::string uuv_out = parser.value("uuv-out").toStdString();
    if (auto s = core::saveUuvModel(uuv_out, result->fit.uuv); !s) {
      std::fprintf(stderr, "calibrate: %s\n", s.message().c_str());
      return 1;
    }
    if (auto back = core::loadUuvModel(uuv_out); !back) {
      std::fprintf(stderr, "calibrate: the written UUV model does not load back: %s\n", back.error().c_str());
      return 1;
    }
    std::printf("Wrote %s\n", uuv_out.c_str());
  }
  if (parser.isSet("json")) {
    const QJsonObject json = calibrationReportJson(inputs, collected->camera, collected->uuv, result.value(), timing);
    if (auto s = core::writeJsonAtomically(parser.value("json").toStdString(), json); !s) {
      std::fprintf(stderr, "calibrate: %s\n", s.message().c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace docksight::cli
