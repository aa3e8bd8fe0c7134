// docksight-cli process: the pipeline on a sequence directory (open loop: exposure commands are
// recorded, not applied) or on the live simulator (closed loop: they change the rendered frames).
#include <cstdio>

#include <QCommandLineParser>

#include "commands.hpp"
#include "docksight/detection/detections_csv.hpp"
#include "docksight/io/results_csv.hpp"
#include "docksight/io/sequence.hpp"
#include "pipeline_setup.hpp"

namespace docksight::cli {

int runProcessCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Run the pipeline and write one results row per frame.\n"
      "  docksight-cli process --input DIR --out results.csv [--config FILE] [--single-frame]\n"
      "  docksight-cli process --source simulator --scenario NAME [--seed N] --out results.csv --truth-out truth.csv");
  parser.addHelpOption();
  addPipelineRunOptions(parser);
  parser.addOption({"out", "Results CSV to write.", "file"});
  parser.addOption({"truth-out", "Write the ground truth of every processed frame (truth.csv format).", "file"});
  parser.addOption({"summary", "Print a summary line once per second of frame time."});
  parser.process(arguments);

  if (!parser.isSet("out")) {
    std::fprintf(stderr, "process: --out results.csv is required\n");
    return 2;
  }
  if (!parser.isSet("input") && !parser.isSet("source") && !parser.isSet("config") && !parser.isSet("scenario")) {
    std::fprintf(stderr, "process: give --input DIR or --source simulator --scenario NAME\n");
    return 2;
  }
  auto setup = setUpPipeline(parser);
  if (!setup.session) {
    std::fprintf(stderr, "process: %s\n", setup.error.c_str());
    return setup.exit_code;
  }
  core::Pipeline& pipeline = *setup.session->pipeline;

  auto results = core::ResultsCsvWriter::create(parser.value("out").toStdString());
  if (!results) {
    std::fprintf(stderr, "process: %s\n", results.error().c_str());
    return 1;
  }
  std::unique_ptr<core::TruthCsvWriter> truth;
  if (parser.isSet("truth-out")) {
    auto writer = core::TruthCsvWriter::create(parser.value("truth-out").toStdString(), pipeline.uuv());
    if (!writer) {
      std::fprintf(stderr, "process: %s\n", writer.error().c_str());
      return 1;
    }
    truth = std::move(writer).value();
  }
  std::unique_ptr<core::DetectionsCsvWriter> detections;
  if (parser.isSet("detections-out")) {
    auto writer = core::DetectionsCsvWriter::create(parser.value("detections-out").toStdString());
    if (!writer) {
      std::fprintf(stderr, "process: %s\n", writer.error().c_str());
      return 1;
    }
    detections = std::move(writer).value();
  }

  if (auto s = pipeline.start(); !s) {
    std::fprintf(stderr, "process: %s\n", s.message().c_str());
    return 1;
  }
  const long long limit = frameLimit(parser);
  const bool summary = parser.isSet("summary");
  long long processed = 0;
  long long frames_without_truth = 0;
  double next_summary_s = 0.0;
  int exit_code = 0;
  while (limit == 0 || processed < limit) {
    auto result = pipeline.step();
    if (!result) {
      if (result.status().code() == core::StatusCode::EndOfStream) break;
      std::fprintf(stderr, "process: %s\n", result.error().c_str());
      exit_code = 1;
      break;
    }
    ++processed;
    for (const auto& event : result->events) std::fprintf(stderr, "[frame %llu] %s\n",
                                                          static_cast<unsigned long long>(result->sequence), event.c_str());
    if (auto s = results.value()->write(result.value()); !s) {
      std::fprintf(stderr, "process: %s\n", s.message().c_str());
      exit_code = 1;
      break;
    }
    if (truth) {
      if (result->frame && result->frame->truth) {
        if (auto s = truth->write(result->sequence, *result->frame->truth); !s) {
          std::fprintf(stderr, "process: %s\n", s.message().c_str());
          exit_code = 1;
          break;
        }
      } else {
        ++frames_without_truth;
      }
    }
    if (detections)
      if (auto s = detections->write(result.value(), pipeline.uuv()); !s) {
        std::fprintf(stderr, "process: %s\n", s.message().c_str());
        exit_code = 1;
        break;
      }
    const double t_s = static_cast<double>(result->timestamp_ns) * 1e-9;
    if (summary && t_s >= next_summary_s) {
      std::printf("%s\n", summaryLine(result.value()).c_str());
      std::fflush(stdout);
      next_summary_s = t_s + 1.0;
    }
  }
  pipeline.stop();
  (void)results.value()->flush();
  if (truth) (void)truth->flush();
  if (detections) (void)detections->flush();
  if (frames_without_truth > 0)
    std::fprintf(stderr, "process: %lld frames had no ground truth to write\n", frames_without_truth);
  std::printf("process: %lld frames -> %s\n", processed, qPrintable(parser.value("out")));
  return exit_code;
}

}  // namespace docksight::cli
