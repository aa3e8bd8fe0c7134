#include "process_rig.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "docksight/cli_options.hpp"
#include "docksight/io/results_csv.hpp"
#include "docksight/io/rig_file.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/parameter_owners.hpp"
#include "docksight/pipeline/rig_fusion.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/stop_signals.hpp"
#include "output_paths.hpp"
#include "pipeline_setup.hpp"

namespace docksight::cli {

namespace {

constexpr const char* kDefaultRigSolver = "multi-camera";

struct RigCameraRun final {
  std::string name;
  std::unique_ptr<core::Pipeline> pipeline;
  std::unique_ptr<core::ResultsCsvWriter> results;  // --per-camera-out
};

// The run's configuration for one camera: the options' configuration reading that camera's
// sequence, with the camera model its rig entry names; no pose filter (the configuration's
// filter smooths the rig's pose) and no pose outputs (the rig's pose is the one that leaves the
// process).
core::Result<core::Configuration> cameraConfiguration(core::Configuration configuration,
                                                      const core::PluginRegistry& registry,
                                                      const core::RigCamera& camera, const std::string& sequence,
                                                      const std::string& rig_solver_id) {
  auto source = core::sourceForInput(registry, sequence, std::nullopt);
  if (!source) return source.status();
  const core::PluginInfo* info = registry.find(core::PluginKind::Source, source.value());
  configuration.source = source.value();
  configuration.parameters[source.value()].insert(QString::fromStdString(info->hints.input_parameter),
                                                  QString::fromStdString(sequence));
  configuration.camera_path = camera.camera_path;
  // The rig solver's and the filter's parameters are the rig's, not a camera's (unless the
  // camera's own solver is the same plugin).
  for (const std::string& owner : {rig_solver_id, configuration.filter}) {
    if (owner.empty() || owner == configuration.solver) continue;
    configuration.parameters.erase(owner);
    configuration.default_parameters.erase(owner);
  }
  configuration.filter.clear();
  configuration.outputs.clear();
  return configuration;
}

core::Result<std::unique_ptr<core::PoseSolver>> rigSolver(core::PluginRegistry& registry,
                                                          const core::Configuration& configuration,
                                                          const std::string& id) {
  const core::PluginInfo* info = registry.find(core::PluginKind::Solver, id);
  if (!info) return core::Status::error("--rig-solver " + id + ": no such solver plugin");
  auto solver = registry.createSolver(id);
  if (!solver) return solver.status();
  auto values = core::ownerValues(configuration, id, info->schema);
  if (!values) return values.status();
  if (auto s = solver.value()->setParameters(values.value()); !s) return core::Status::error(id + ": " + s.message());
  return solver;
}

// The configuration's filter for the rig's pose; none when it names none.
core::Result<std::unique_ptr<core::PoseFilter>> rigFilter(core::PluginRegistry& registry,
                                                          const core::Configuration& configuration) {
  if (!configuration.hasFilter()) return std::unique_ptr<core::PoseFilter>();
  const core::PluginInfo* info = registry.find(core::PluginKind::Filter, configuration.filter);
  if (!info) return core::Status::error("--filter " + configuration.filter + ": no such filter plugin");
  auto filter = registry.createFilter(configuration.filter);
  if (!filter) return filter.status();
  auto values = core::ownerValues(configuration, configuration.filter, info->schema);
  if (!values) return values.status();
  if (auto s = filter.value()->setParameters(values.value()); !s)
    return core::Status::error(configuration.filter + ": " + s.message());
  return filter;
}

}  // namespace

void addRigProcessOptions(QCommandLineParser& parser) {
  parser.addOption({"rig",
                    "A rig directory (simulate --rig): every camera's sequence through its own pipeline, their "
                    "identified LEDs solved together per instant; the pose is in the rig's common frame.",
                    "dir"});
  parser.addOption({"rig-solver", "With --rig: the solver that takes every camera's LEDs (default multi-camera).", "id"});
  parser.addOption({"per-camera-out",
                    "With --rig: also write each camera's own results (its single-camera pose, in its own axes) "
                    "to DIR/<camera name>.csv.",
                    "dir"});
}

int runRigProcess(const QCommandLineParser& parser, long long frame_limit) {
  for (const char* excluded : {"input", "source", "scenario", "detections-out"}) {
    if (!parser.isSet(excluded)) continue;
    std::fprintf(stderr, "process: --rig excludes --%s (the rig directory names each camera's sequence)\n", excluded);
    return 2;
  }
  const std::string rig_directory = parser.value("rig").toStdString();
  const std::string rig_path = (std::filesystem::path(rig_directory) / "rig.json").string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(rig_path, error)) {
    std::fprintf(stderr, "process: --rig %s: no rig.json there (a rig directory is written by simulate --rig)\n",
                 rig_directory.c_str());
    return 1;
  }
  auto rig = core::loadCameraRig(rig_path);
  if (!rig) {
    std::fprintf(stderr, "process: %s\n", rig.error().c_str());
    return 1;
  }

  auto registry = core::loadInstalledPlugins();
  auto base = runConfigurationFrom(parser, *registry);
  if (!base) {
    std::fprintf(stderr, "process: %s\n", base.error().c_str());
    return 2;
  }

  // What is written must not be what is read.
  std::vector<NamedPath> outputs{{"--out", parser.value("out").toStdString()}};
  if (parser.isSet("truth-out")) outputs.push_back({"--truth-out", parser.value("truth-out").toStdString()});
  const std::string per_camera_directory = parser.value("per-camera-out").toStdString();
  std::vector<NamedPath> directories{{"--rig", rig_directory}};
  std::vector<RigCameraRun> cameras;
  for (const core::RigCamera& camera : rig->cameras) {
    const std::string sequence = (std::filesystem::path(rig_directory) / camera.name).string();
    directories.push_back({"--rig " + camera.name, sequence});
    if (!per_camera_directory.empty())
      outputs.push_back({"--per-camera-out", (std::filesystem::path(per_camera_directory) / (camera.name + ".csv")).string()});
  }
  std::vector<NamedPath> files;
  if (parser.isSet("config")) files.push_back({"--config", parser.value("config").toStdString()});
  if (auto s = checkOutputPaths(outputs, files, directories); !s) {
    std::fprintf(stderr, "process: %s\n", s.message().c_str());
    return 2;
  }

  const std::string solver_id = parser.isSet("rig-solver") ? parser.value("rig-solver").toStdString() : kDefaultRigSolver;
  for (const core::RigCamera& camera : rig->cameras) {
    const std::string sequence = (std::filesystem::path(rig_directory) / camera.name).string();
    auto configuration = cameraConfiguration(base.value(), *registry, camera, sequence, solver_id);
    if (!configuration) {
      std::fprintf(stderr, "process: camera '%s': %s\n", camera.name.c_str(), configuration.error().c_str());
      return 1;
    }
    auto pipeline = core::Pipeline::create(*registry, configuration.value());
    if (!pipeline) {
      std::fprintf(stderr, "process: camera '%s': %s\n", camera.name.c_str(), pipeline.error().c_str());
      return 1;
    }
    cameras.push_back({camera.name, std::move(pipeline).value(), nullptr});
  }
  const core::UuvModel& uuv = cameras.front().pipeline->uuv();
  for (std::size_t c = 1; c < cameras.size(); ++c) {
    if (cameras[c].pipeline->uuv().leds.size() == uuv.leds.size()) continue;
    std::fprintf(stderr, "process: camera '%s' has a UUV model of %zu LEDs, camera '%s' one of %zu\n",
                 cameras[c].name.c_str(), cameras[c].pipeline->uuv().leds.size(), cameras.front().name.c_str(),
                 uuv.leds.size());
    return 1;
  }

  auto solver = rigSolver(*registry, base.value(), solver_id);
  if (!solver) {
    std::fprintf(stderr, "process: %s\n", solver.error().c_str());
    return 2;
  }
  auto filter = rigFilter(*registry, base.value());
  if (!filter) {
    std::fprintf(stderr, "process: %s\n", filter.error().c_str());
    return 2;
  }
  // The rig's checks read the pipeline owner's parameters, as one camera's do.
  auto pipeline_settings = core::pipelineParameterBinder().apply(
      cameras.front().pipeline->valuesOf(std::string(core::kPipelineOwner)), core::pipelineParameterBinder().defaults());
  if (!pipeline_settings) {
    std::fprintf(stderr, "process: %s\n", pipeline_settings.error().c_str());
    return 2;
  }
  auto fusion = core::RigFusion::create(rig.value(), uuv, std::move(solver).value(), solver_id,
                                        std::move(filter).value(), pipeline_settings.value());
  if (!fusion) {
    std::fprintf(stderr, "process: %s\n", fusion.error().c_str());
    return 2;
  }

  auto results = core::ResultsCsvWriter::create(parser.value("out").toStdString(), uuv);
  if (!results) {
    std::fprintf(stderr, "process: %s\n", results.error().c_str());
    return 1;
  }
  std::unique_ptr<core::TruthCsvWriter> truth;
  if (parser.isSet("truth-out")) {
    auto writer = core::TruthCsvWriter::create(parser.value("truth-out").toStdString(), uuv);
    if (!writer) {
      std::fprintf(stderr, "process: %s\n", writer.error().c_str());
      return 1;
    }
    truth = std::move(writer).value();
  }
  if (!per_camera_directory.empty()) {
    if (!std::filesystem::create_directories(per_camera_directory, error) && error) {
      std::fprintf(stderr, "process: --per-camera-out %s: %s\n", per_camera_directory.c_str(), error.message().c_str());
      return 1;
    }
    for (RigCameraRun& camera : cameras) {
      auto writer = core::ResultsCsvWriter::create(
          (std::filesystem::path(per_camera_directory) / (camera.name + ".csv")).string(), camera.pipeline->uuv());
      if (!writer) {
        std::fprintf(stderr, "process: %s\n", writer.error().c_str());
        return 1;
      }
      camera.results = std::move(writer).value();
    }
  }

  for (RigCameraRun& camera : cameras) {
    if (auto s = camera.pipeline->start(); !s) {
      std::fprintf(stderr, "process: camera '%s': %s\n", camera.name.c_str(), s.message().c_str());
      return 1;
    }
  }
  core::installStopSignals();
  const bool summary = parser.isSet("summary");
  long long processed = 0;
  long long frames_without_truth = 0;
  double next_summary_s = 0.0;
  while ((frame_limit == 0 || processed < frame_limit) && !core::stopRequested()) {
    std::vector<core::FrameResult> instant;
    std::vector<std::string> ended_cameras;
    for (RigCameraRun& camera : cameras) {
      auto result = camera.pipeline->step();
      if (!result) {
        if (result.status().code() == core::StatusCode::EndOfStream) {
          ended_cameras.push_back(camera.name);
          continue;
        }
        std::fprintf(stderr, "process: camera '%s': %s\n", camera.name.c_str(), result.error().c_str());
        return 1;
      }
      if (!result->frame_problem.empty()) {
        std::fprintf(stderr, "process: camera '%s': frame %llu: %s\n", camera.name.c_str(),
                     static_cast<unsigned long long>(result->sequence), result->frame_problem.c_str());
        return 1;
      }
      instant.push_back(std::move(result).value());
    }
    if (!ended_cameras.empty()) {
      if (ended_cameras.size() != cameras.size())
        std::fprintf(stderr, "process: camera '%s' has no more frames while others have; the rig stops here\n",
                     ended_cameras.front().c_str());
      break;
    }
    auto fused = fusion.value()->fuse(instant);
    if (!fused) {
      std::fprintf(stderr, "process: %s\n", fused.error().c_str());
      return 1;
    }
    for (const auto& event : fused->events)
      std::fprintf(stderr, "[frame %llu] %s\n", static_cast<unsigned long long>(fused->sequence), event.c_str());
    ++processed;
    if (auto s = results.value()->write(fused.value()); !s) {
      std::fprintf(stderr, "process: %s\n", s.message().c_str());
      return 1;
    }
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      if (!cameras[c].results) continue;
      if (auto s = cameras[c].results->write(instant[c]); !s) {
        std::fprintf(stderr, "process: %s\n", s.message().c_str());
        return 1;
      }
    }
    if (truth) {
      std::vector<const core::GroundTruth*> truths;
      for (const core::FrameResult& result : instant)
        truths.push_back(result.frame && result.frame->truth ? result.frame->truth.get() : nullptr);
      if (const auto common = core::rigTruth(rig.value(), truths)) {
        if (auto s = truth->write(fused->sequence, *common); !s) {
          std::fprintf(stderr, "process: %s\n", s.message().c_str());
          return 1;
        }
      } else {
        ++frames_without_truth;
      }
    }
    const double t_s = static_cast<double>(fused->timestamp_ns) * 1e-9;
    if (summary && t_s >= next_summary_s) {
      std::printf("%s\n", summaryLine(fused.value()).c_str());
      std::fflush(stdout);
      next_summary_s = t_s + 1.0;
    }
  }
  for (RigCameraRun& camera : cameras) camera.pipeline->stop();
  core::Status finished = results.value()->finish();
  if (truth)
    if (auto s = truth->finish(); finished && !s) finished = s;
  for (RigCameraRun& camera : cameras)
    if (camera.results)
      if (auto s = camera.results->finish(); finished && !s) finished = s;
  if (!finished) {
    std::fprintf(stderr, "process: %s\n", finished.message().c_str());
    return 1;
  }
  if (frames_without_truth > 0) std::fprintf(stderr, "process: %lld frames had no ground truth to write\n", frames_without_truth);
  if (core::stopRequested()) {
    std::fprintf(stderr, "process: stopped by a signal after %lld frames; the outputs hold them\n", processed);
    return core::stopExitCode();
  }
  std::printf("process: %lld frames of %zu cameras -> %s\n", processed, cameras.size(), qPrintable(parser.value("out")));
  return 0;
}

}  // namespace docksight::cli
