// docksight-cli process: the pipeline on a sequence directory (open loop: exposure commands are
// recorded, not applied) or on the live simulator (closed loop: they change the rendered frames).
//
// Outputs are written beside their targets and appear, whole, only when the run ends well or
// is stopped by SIGINT/SIGTERM after a complete frame; a run that fails leaves existing files
// as they were.
#include <cstdio>
#include <filesystem>
#include <memory>

#include <QCommandLineParser>

#include "commands.hpp"
#include "docksight/detection/detections_csv.hpp"
#include "docksight/io/results_csv.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/stop_signals.hpp"
#include "output_paths.hpp"
#include "pipeline_setup.hpp"
#include "process_rig.hpp"

namespace docksight::cli {

namespace {

// What each pose output did; dropped datagrams (an absent or slow receiver) are normal, so this
// goes to stderr as information, not as an error.
void printOutputCounters(const core::Pipeline& pipeline) {
  const auto ids = pipeline.outputIds();
  const auto counters = pipeline.outputCounters();
  for (std::size_t i = 0; i < ids.size() && i < counters.size(); ++i)
    std::fprintf(stderr, "process: output %s: %llu sent, %llu dropped, %llu failed, %llu skipped\n", ids[i].c_str(),
                 static_cast<unsigned long long>(counters[i].sent), static_cast<unsigned long long>(counters[i].dropped),
                 static_cast<unsigned long long>(counters[i].failed),
                 static_cast<unsigned long long>(counters[i].skipped));
}

}  // namespace

namespace {

// The run's outputs, in the order they were asked for.
struct Outputs final {
  std::unique_ptr<core::ResultsCsvWriter> results;
  std::unique_ptr<core::TruthCsvWriter> truth;
  std::unique_ptr<core::DetectionsCsvWriter> detections;
  long long frames_without_truth = 0;

  core::Status write(const core::FrameResult& result, const core::UuvModel& uuv) {
    if (auto s = results->write(result); !s) return s;
    if (truth) {
      if (result.frame && result.frame->truth) {
        if (auto s = truth->write(result.sequence, *result.frame->truth); !s) return s;
      } else {
        ++frames_without_truth;
      }
    }
    if (detections) return detections->write(result, uuv);
    return core::Status::ok();
  }

  // Every output at its name, or the first reason one is not.
  core::Status finish() {
    core::Status status = results->finish();
    for (const auto& next : {truth ? truth->finish() : core::Status::ok(),
                             detections ? detections->finish() : core::Status::ok()})
      if (status && !next) status = next;
    return status;
  }
};

core::Status inputsAreSafe(const QCommandLineParser& parser, const PipelineSession& session) {
  std::vector<NamedPath> outputs{{"--out", parser.value("out").toStdString()}};
  for (const char* option : {"truth-out", "detections-out"})
    if (parser.isSet(option)) outputs.push_back({std::string("--") + option, parser.value(option).toStdString()});
  std::vector<NamedPath> files;
  std::vector<NamedPath> directories;
  if (parser.isSet("config")) files.push_back({"--config", parser.value("config").toStdString()});
  if (const std::string input = inputPathOf(session); !input.empty()) {
    std::error_code error;
    if (std::filesystem::is_directory(input, error)) directories.push_back({"--input", input});
    else files.push_back({"--input", input});
  }
  return checkOutputPaths(outputs, files, directories);
}

}  // namespace

int runProcessCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Run the pipeline and write one results row per frame.\n"
      "  docksight-cli process --input DIR --out results.csv [--config FILE] [--single-frame]\n"
      "  docksight-cli process --source simulator --scenario NAME [--seed N] --out results.csv --truth-out truth.csv\n"
      "  docksight-cli process --rig DIR --out results.csv [--truth-out truth.csv] [--per-camera-out DIR2]\n"
      "The outputs appear when the run ends (or stops on SIGINT/SIGTERM); a failed run leaves existing files as\n"
      "they were.");
  parser.addHelpOption();
  addPipelineRunOptions(parser);
  parser.addOption({"out", "Results CSV to write.", "file"});
  parser.addOption({"truth-out", "Write the ground truth of every processed frame (truth.csv format).", "file"});
  parser.addOption({"summary", "Print a summary line once per second of frame time."});
  addRigProcessOptions(parser);
  parser.process(arguments);

  if (!parser.isSet("out")) {
    std::fprintf(stderr, "process: --out results.csv is required\n");
    return 2;
  }
  if (parser.isSet("rig")) {
    const auto rig_limit = frameLimit(parser);
    if (!rig_limit) {
      std::fprintf(stderr, "process: %s\n", rig_limit.error().c_str());
      return 2;
    }
    return runRigProcess(parser, rig_limit.value());
  }
  for (const char* rig_only : {"rig-solver", "per-camera-out"}) {
    if (!parser.isSet(rig_only)) continue;
    std::fprintf(stderr, "process: --%s applies with --rig only\n", rig_only);
    return 2;
  }
  if (!parser.isSet("input") && !parser.isSet("source") && !parser.isSet("config") && !parser.isSet("scenario")) {
    std::fprintf(stderr, "process: give --input DIR or --source simulator --scenario NAME\n");
    return 2;
  }
  const auto limit = frameLimit(parser);
  if (!limit) {
    std::fprintf(stderr, "process: %s\n", limit.error().c_str());
    return 2;
  }
  auto setup = setUpPipeline(parser);
  if (!setup.session) {
    std::fprintf(stderr, "process: %s\n", setup.error.c_str());
    return setup.exit_code;
  }
  core::Pipeline& pipeline = *setup.session->pipeline;
  if (auto s = inputsAreSafe(parser, *setup.session); !s) {
    std::fprintf(stderr, "process: %s\n", s.message().c_str());
    return 2;
  }

  Outputs outputs;
  auto results = core::ResultsCsvWriter::create(parser.value("out").toStdString(), pipeline.uuv());
  if (!results) {
    std::fprintf(stderr, "process: %s\n", results.error().c_str());
    return 1;
  }
  outputs.results = std::move(results).value();
  if (parser.isSet("truth-out")) {
    auto writer = core::TruthCsvWriter::create(parser.value("truth-out").toStdString(), pipeline.uuv());
    if (!writer) {
      std::fprintf(stderr, "process: %s\n", writer.error().c_str());
      return 1;
    }
    outputs.truth = std::move(writer).value();
  }
  if (parser.isSet("detections-out")) {
    auto writer = core::DetectionsCsvWriter::create(parser.value("detections-out").toStdString());
    if (!writer) {
      std::fprintf(stderr, "process: %s\n", writer.error().c_str());
      return 1;
    }
    outputs.detections = std::move(writer).value();
  }

  if (auto s = pipeline.start(); !s) {
    std::fprintf(stderr, "process: %s\n", s.message().c_str());
    return 1;
  }
  core::installStopSignals();
  const bool summary = parser.isSet("summary");
  long long processed = 0;
  double next_summary_s = 0.0;
  while ((limit.value() == 0 || processed < limit.value()) && !core::stopRequested()) {
    auto result = pipeline.step();
    if (!result) {
      if (result.status().code() == core::StatusCode::EndOfStream) break;
      std::fprintf(stderr, "process: %s\n", result.error().c_str());
      return 1;  // the outputs are dropped: existing files stay as they were
    }
    for (const auto& event : result->events)
      std::fprintf(stderr, "[frame %llu] %s\n", static_cast<unsigned long long>(result->sequence), event.c_str());
    if (!result->frame) continue;  // a live source gave no frame in time: nothing to write, the tracker saw the gap
    if (!result->frame_problem.empty()) {
      std::fprintf(stderr, "process: frame %llu: %s\n", static_cast<unsigned long long>(result->sequence),
                   result->frame_problem.c_str());
      return 1;
    }
    ++processed;
    if (auto s = outputs.write(result.value(), pipeline.uuv()); !s) {
      std::fprintf(stderr, "process: %s\n", s.message().c_str());
      return 1;
    }
    const double t_s = static_cast<double>(result->timestamp_ns) * 1e-9;
    if (summary && t_s >= next_summary_s) {
      std::printf("%s\n", summaryLine(result.value()).c_str());
      std::fflush(stdout);
      next_summary_s = t_s + 1.0;
    }
  }
  pipeline.stop();
  if (auto s = outputs.finish(); !s) {
    std::fprintf(stderr, "process: %s\n", s.message().c_str());
    return 1;
  }
  if (outputs.frames_without_truth > 0)
    std::fprintf(stderr, "process: %lld frames had no ground truth to write\n", outputs.frames_without_truth);
  printOutputCounters(pipeline);
  if (core::stopRequested()) {
    std::fprintf(stderr, "process: stopped by a signal after %lld frames; the outputs hold them\n", processed);
    return core::stopExitCode();
  }
  std::printf("process: %lld frames -> %s\n", processed, qPrintable(parser.value("out")));
  return 0;
}

}  // namespace docksight::cli
