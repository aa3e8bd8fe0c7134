// docksight-cli record: runs the pipeline on a source and records every frame with its results
// into a recording directory (a sequence directory with results.csv, detections.csv,
// configuration.json and recording.json beside the frames; see core/io/recording_writer.hpp).
//
// A live source (a camera, the simulator in real time) is never held up by the disk: frames the
// writer cannot take are counted and reported. A source that waits for its reader (a file, the
// simulator running free) waits for the writer instead, and every frame is recorded.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <QCommandLineParser>
#include <QJsonObject>

#include "commands.hpp"
#include "docksight/io/recording_description.hpp"
#include "docksight/io/recording_writer.hpp"
#include "docksight/stop_signals.hpp"
#include "pipeline_setup.hpp"

namespace docksight::cli {

namespace {

core::Result<double> secondsLimit(const QCommandLineParser& parser) {
  if (!parser.isSet("seconds")) return 0.0;
  bool ok = false;
  const double seconds = parser.value("seconds").trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(seconds) || seconds <= 0.0 || seconds > 1.0e7)
    return core::Status::error("--seconds must be a number of seconds above 0, not '" +
                               parser.value("seconds").toStdString() + "'");
  return seconds;
}

core::Result<int> wholeNumberOption(const QCommandLineParser& parser, const char* name, int low, int high) {
  bool ok = false;
  const int value = parser.value(name).trimmed().toInt(&ok);
  if (!ok || value < low || value > high)
    return core::Status::error(std::string("--") + name + " must be a whole number from " + std::to_string(low) +
                               " to " + std::to_string(high) + ", not '" + parser.value(name).toStdString() + "'");
  return value;
}

void printCounts(const core::RecordingStats& stats, const std::string& directory) {
  std::printf("record: %llu frames -> %s (%.1f MB, %.0f bytes per frame); queue high-water %zu; refused (queue full) "
              "%llu\n",
              static_cast<unsigned long long>(stats.frames_written), directory.c_str(),
              static_cast<double>(stats.bytes_written) * 1e-6,
              stats.frames_written ? static_cast<double>(stats.bytes_written) / static_cast<double>(stats.frames_written)
                                   : 0.0,
              stats.queue_high_water, static_cast<unsigned long long>(stats.frames_overflowed));
}

}  // namespace

int runRecordCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Run the pipeline on a source and record every frame with its results.\n"
      "  docksight-cli record --source ID --out DIR [--frames N | --seconds S] [pipeline options]\n"
      "DIR must be new or empty. It becomes a sequence directory that `process --input DIR` reads, with\n"
      "results.csv, detections.csv, configuration.json and recording.json beside the frames.");
  parser.addHelpOption();
  addPipelineRunOptions(parser);
  parser.addOption({"out", "The recording directory to create.", "dir"});
  parser.addOption({"seconds", "Stop after this many seconds of frame time.", "s"});
  parser.addOption({"queue-frames", "Frames the writer may hold waiting for the disk (1..4096).", "n", "64"});
  parser.addOption({"png-compression", "zlib level of the PNG frames, 0 (fastest) to 9 (smallest); lossless at any.",
                    "level", "1"});
  parser.addOption({"summary", "Print a summary line once per second of frame time."});
  parser.process(arguments);

  if (!parser.isSet("out")) {
    std::fprintf(stderr, "record: --out DIR is required\n");
    return 2;
  }
  if (parser.isSet("detections-out")) {
    std::fprintf(stderr, "record: the recording holds detections.csv; --detections-out is for process\n");
    return 2;
  }
  if (parser.isSet("frames") && parser.isSet("seconds")) {
    std::fprintf(stderr, "record: give --frames or --seconds, not both\n");
    return 2;
  }
  const auto frames = frameLimit(parser);
  const auto seconds = secondsLimit(parser);
  const auto queue_frames = wholeNumberOption(parser, "queue-frames", 1, 4096);
  const auto compression = wholeNumberOption(parser, "png-compression", 0, 9);
  for (const core::Status* status : {&frames.status(), &seconds.status(), &queue_frames.status(), &compression.status()})
    if (!*status) {
      std::fprintf(stderr, "record: %s\n", status->message().c_str());
      return 2;
    }
  auto setup = setUpPipeline(parser);
  if (!setup.session) {
    std::fprintf(stderr, "record: %s\n", setup.error.c_str());
    return setup.exit_code;
  }
  PipelineSession& session = *setup.session;
  core::Pipeline& pipeline = *session.pipeline;
  const std::string directory = parser.value("out").toStdString();
  if (const std::string input = inputPathOf(session); !input.empty()) {
    std::error_code error;
    if (std::filesystem::equivalent(input, directory, error)) {
      std::fprintf(stderr, "record: --out %s is the recording being played\n", directory.c_str());
      return 2;
    }
  }

  if (auto s = pipeline.start(); !s) {
    std::fprintf(stderr, "record: %s\n", s.message().c_str());
    return 1;
  }
  core::RecordingOptions options;
  options.queue_frames = static_cast<std::size_t>(queue_frames.value());
  options.png_compression = compression.value();
  auto writer = core::RecordingWriter::start(directory, pipeline.camera(), pipeline.uuv(),
                                             core::recordingDescription(session.configuration, *session.registry,
                                                                                     pipeline.sourceCapabilities()),
                                             core::replayConfiguration(session.configuration), options);
  if (!writer) {
    pipeline.stop();
    std::fprintf(stderr, "record: %s\n", writer.error().c_str());
    return 1;
  }
  core::RecordingWriter& recording = *writer.value();
  const auto submit_mode = pipeline.sourceCapabilities().live ? core::RecordingWriter::Submit::NeverWait
                                                              : core::RecordingWriter::Submit::WaitForRoom;

  core::installStopSignals();
  const bool summary = parser.isSet("summary");
  long long processed = 0;
  std::optional<std::int64_t> first_timestamp_ns;
  double next_summary_s = 0.0;
  int exit_code = 0;
  std::uint64_t overflow_reported = 0;
  while ((frames.value() == 0 || processed < frames.value()) && !core::stopRequested()) {
    auto result = pipeline.step();
    if (!result) {
      if (result.status().code() == core::StatusCode::EndOfStream) break;
      std::fprintf(stderr, "record: %s\n", result.error().c_str());
      exit_code = 1;
      break;
    }
    for (const auto& event : result->events)
      std::fprintf(stderr, "[frame %llu] %s\n", static_cast<unsigned long long>(result->sequence), event.c_str());
    // A live source that gave no frame in time (or lost its camera): nothing to record, the
    // tracker saw the gap, and the recording resumes with the camera's next frame.
    if (!result->frame) continue;
    if (!result->frame_problem.empty()) {
      std::fprintf(stderr, "record: frame %llu not processed: %s\n", static_cast<unsigned long long>(result->sequence),
                   result->frame_problem.c_str());
      exit_code = 1;
      break;
    }
    if (!first_timestamp_ns) first_timestamp_ns = result->timestamp_ns;
    const double elapsed_s = static_cast<double>(result->timestamp_ns - *first_timestamp_ns) * 1e-9;
    if (seconds.value() > 0.0 && elapsed_s >= seconds.value()) break;
    ++processed;
    const double t_s = static_cast<double>(result->timestamp_ns) * 1e-9;
    auto shared = std::make_shared<const core::FrameResult>(std::move(result).value());
    if (summary && t_s >= next_summary_s) {
      std::printf("%s\n", summaryLine(*shared).c_str());
      std::fflush(stdout);
      next_summary_s = t_s + 1.0;
    }
    recording.submit(std::move(shared), submit_mode);
    const core::RecordingStats stats = recording.stats();
    if (stats.failed) {
      std::fprintf(stderr, "record: the recording stopped: %s\n", stats.error.c_str());
      exit_code = 1;
      break;
    }
    if (stats.frames_overflowed > overflow_reported) {
      std::fprintf(stderr, "record: %llu frames not recorded so far: the disk did not keep up (queue of %zu full)\n",
                   static_cast<unsigned long long>(stats.frames_overflowed), options.queue_frames);
      overflow_reported = stats.frames_overflowed;
    }
  }
  pipeline.stop();
  const core::Status finished = recording.finish();
  const core::RecordingStats stats = recording.stats();
  printCounts(stats, directory);
  if (!finished) {
    std::fprintf(stderr, "record: %s\n", finished.message().c_str());
    return 1;
  }
  if (exit_code != 0) return exit_code;
  if (core::stopRequested()) {
    std::fprintf(stderr, "record: stopped by a signal after %lld frames; the recording holds them\n", processed);
    return core::stopExitCode();
  }
  return stats.frames_overflowed > 0 ? 3 : 0;
}

}  // namespace docksight::cli
