#include "simulate_rig.hpp"

#include <cstdio>

#include <QDir>
#include <QFileInfo>

#include "controller_exposure.hpp"
#include "docksight/config.hpp"
#include "docksight/io/json_file.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/io/rig_file.hpp"
#include "docksight/stop_signals.hpp"

namespace docksight::cli {

int runRigSimulate(const core::SimulationRunOptions& options, const std::string& rig_path, const std::string& uuv_option,
                   const std::string& exposure_mode, const std::string& controller_config,
                   const std::map<std::string, std::vector<core::CoverInterval>>& covers) {
  auto rig = core::loadCameraRig(rig_path);
  if (!rig) {
    std::fprintf(stderr, "simulate: %s\n", rig.error().c_str());
    return 1;
  }
  for (const auto& [name, intervals] : covers) {
    if (rig->indexOf(name) >= 0) continue;
    std::fprintf(stderr, "simulate: --cover %s: the rig %s has no camera of that name\n", name.c_str(), rig_path.c_str());
    return 2;
  }
  std::string uuv_path = uuv_option;
  if (uuv_path.empty()) {
    auto defaults = core::loadDefaultConfiguration();
    if (!defaults) {
      std::fprintf(stderr, "simulate: the default configuration: %s\n", defaults.error().c_str());
      return 1;
    }
    uuv_path = defaults->default_uuv_path;
  }
  auto uuv = core::loadUuvModel(uuv_path);
  if (!uuv) {
    std::fprintf(stderr, "simulate: %s\n", uuv.error().c_str());
    return 1;
  }
  // DIR holds the rig's sequences and nothing else: new, empty, or --force.
  const QDir out(QString::fromStdString(options.out_directory));
  if (out.exists() && !out.isEmpty() && !options.into_non_empty_directory) {
    std::fprintf(stderr, "simulate: %s is not empty (give a new directory, or --force)\n", options.out_directory.c_str());
    return 1;
  }
  if (!QDir().mkpath(out.path())) {
    std::fprintf(stderr, "simulate: cannot create %s\n", options.out_directory.c_str());
    return 1;
  }
  core::installStopSignals();
  core::CameraRig written = rig.value();
  for (std::size_t k = 0; k < rig->cameras.size(); ++k) {
    const core::RigCamera& camera = rig->cameras[k];
    core::SimulationRunOptions run = options;
    run.out_directory = out.filePath(QString::fromStdString(camera.name)).toStdString();
    run.into_non_empty_directory = false;  // a camera's directory is always new
    run.camera_mount = camera.mount;
    run.noise_seed = options.scenario_options.seed + k * kRigNoiseSeedStride;
    if (const auto covered = covers.find(camera.name); covered != covers.end()) run.lens_covered = covered->second;
    if (core::Status exposure = chooseExposureSource(run, exposure_mode, controller_config, camera.camera_path, uuv_path);
        !exposure) {
      std::fprintf(stderr, "simulate: camera '%s': %s\n", camera.name.c_str(), exposure.message().c_str());
      return 1;
    }
    auto summary = core::runSimulation(run, camera.camera, uuv.value(), [&](std::size_t done, std::size_t total) {
      if (done % 100 == 0 || done == total)
        std::fprintf(stderr, "\rsimulate: camera '%s': %zu / %zu frames", camera.name.c_str(), done, total);
      if (done == total) std::fputc('\n', stderr);
      return !core::stopRequested();
    });
    if (!summary) {
      std::fprintf(stderr, "simulate: camera '%s': %s\n", camera.name.c_str(), summary.error().c_str());
      return 1;
    }
    std::printf("%zu frames written to %s\n", summary->frames_written, summary->directory.c_str());
    if (core::stopRequested()) {
      std::fprintf(stderr, "\nsimulate: stopped by a signal; the rig's sequences are incomplete\n");
      return core::stopExitCode();
    }
    // The copied rig names the model each sequence was rendered with, beside its frames.
    written.cameras[k].camera_file = camera.name + "/camera.json";
  }
  const std::string rig_out = out.filePath("rig.json").toStdString();
  if (core::Status saved = core::writeJsonAtomically(rig_out, core::cameraRigToJson(written)); !saved) {
    std::fprintf(stderr, "simulate: %s\n", saved.message().c_str());
    return 1;
  }
  std::printf("rig written to %s\n", rig_out.c_str());
  return 0;
}

}  // namespace docksight::cli
