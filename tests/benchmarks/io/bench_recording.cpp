// Recording at the report camera's full size: can the writer keep up with a 1392x1040 camera at
// 30 fps while the pipeline runs on the same two cores?
//
//  - record_1392x1040_30fps_with_pipeline: frames rendered beforehand by the simulator are fed
//    at 30 fps (a camera's pace) through the full default pipeline, each result submitted to the
//    writer without waiting, as `docksight-cli record` does for a live camera. Prints frames/s
//    written, bytes per frame, the queue's high-water mark and the frames refused (overflow);
//    keeping up means overflow 0.
//  - writer_capacity_1392x1040: the writer alone, fed as fast as it takes frames, per PNG
//    compression level: the frames/s it can sustain.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "docksight/config.hpp"
#include "docksight/io/recording_writer.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/plugin_registry.hpp"

using namespace docksight::core;

namespace {

constexpr int kFrames = 250;  // the whole docking approach

struct Setup {
  std::unique_ptr<PluginRegistry> registry;
  Configuration configuration;
  std::unique_ptr<Pipeline> pipeline;  // the one that rendered the frames
  std::vector<FramePtr> frames;
  std::string error;
};

// The default pipeline on the docking approach at 1392x1040, with frames rendered ahead of time
// so that rendering does not count against the camera's pace. The scenario keeps its own frame
// rate (its motion is defined per frame, and at 30 fps the tracker would still be initialising
// when the approach ends): the frames are then fed at 30 fps, so the pipeline does the work of
// tracking all the way in while the writer takes a 30 fps camera's stream.
Setup makeSetup() {
  Setup setup;
  setup.registry = std::make_unique<PluginRegistry>(PluginContext{DOCKSIGHT_RESOURCE_DIR, {}});
  setup.registry->loadDirectory(PluginRegistry::defaultPluginDirectory());
  auto configuration = loadDefaultConfiguration();
  if (!configuration) {
    setup.error = configuration.error();
    return setup;
  }
  configuration->source = "simulator";
  configuration->parameters["simulator"] =
      QJsonObject{{"scenario", "docking"}, {"camera", "camera-1392x1040"}};
  auto pipeline = Pipeline::create(*setup.registry, configuration.value());
  if (!pipeline) {
    setup.error = pipeline.error();
    return setup;
  }
  setup.pipeline = std::move(pipeline).value();
  setup.configuration = configuration.value();
  if (auto s = setup.pipeline->start(); !s) {
    setup.error = s.message();
    return setup;
  }
  for (int i = 0; i < kFrames; ++i) {
    auto result = setup.pipeline->step();
    if (!result) {
      setup.error = result.error();
      return setup;
    }
    setup.frames.push_back(result->frame);
  }
  setup.pipeline->stop();
  return setup;
}

std::string freshDirectory(const char* name) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(path);
  return path.string();
}

void record_1392x1040_30fps_with_pipeline(benchmark::State& state) {
  Setup setup = makeSetup();
  if (!setup.error.empty()) {
    state.SkipWithError(setup.error.c_str());
    return;
  }
  RecordingStats stats;
  double elapsed_s = 0.0;
  double pipeline_ms = 0.0;
  double poses = 0.0;
  for (auto _ : state) {
    // A pipeline of its own, which sees the frames for the first time, as live.
    auto pipeline = Pipeline::create(*setup.registry, setup.configuration);
    if (!pipeline) {
      state.SkipWithError(pipeline.error().c_str());
      return;
    }
    const std::string directory = freshDirectory("docksight-bench-recording");
    auto writer = RecordingWriter::start(directory, setup.pipeline->camera(), setup.pipeline->uuv(), {}, {});
    if (!writer) {
      state.SkipWithError(writer.error().c_str());
      return;
    }
    const auto period = std::chrono::microseconds(33'333);
    const auto start = std::chrono::steady_clock::now();
    double processing_s = 0.0;
    for (int i = 0; i < kFrames; ++i) {
      std::this_thread::sleep_until(start + i * period);  // the camera's pace
      const auto before = std::chrono::steady_clock::now();
      auto result = std::make_shared<const FrameResult>(pipeline.value()->process(setup.frames[static_cast<std::size_t>(i)]));
      if (result->measurement && result->measurement->valid) ++poses;
      processing_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
      writer.value()->submit(std::move(result), RecordingWriter::Submit::NeverWait);
    }
    if (auto s = writer.value()->finish(); !s) {
      state.SkipWithError(s.message().c_str());
      return;
    }
    elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats = writer.value()->stats();
    pipeline_ms = 1e3 * processing_s / kFrames;
    std::filesystem::remove_all(directory);
  }
  state.counters["written_fps"] = static_cast<double>(stats.frames_written) / elapsed_s;
  state.counters["bytes_per_frame"] =
      stats.frames_written ? static_cast<double>(stats.bytes_written) / static_cast<double>(stats.frames_written) : 0.0;
  state.counters["queue_high_water"] = static_cast<double>(stats.queue_high_water);
  state.counters["overflow"] = static_cast<double>(stats.frames_overflowed);
  state.counters["pipeline_ms"] = pipeline_ms;
  state.counters["frames_with_pose"] = poses;
}

void writer_capacity_1392x1040(benchmark::State& state) {
  static const Setup setup = makeSetup();
  if (!setup.error.empty()) {
    state.SkipWithError(setup.error.c_str());
    return;
  }
  RecordingOptions options;
  options.png_compression = static_cast<int>(state.range(0));
  RecordingStats stats;
  double elapsed_s = 0.0;
  for (auto _ : state) {
    const std::string directory = freshDirectory("docksight-bench-capacity");
    auto writer = RecordingWriter::start(directory, setup.pipeline->camera(), setup.pipeline->uuv(), {}, {}, options);
    if (!writer) {
      state.SkipWithError(writer.error().c_str());
      return;
    }
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < kFrames; ++i) {
      auto result = std::make_shared<FrameResult>();
      result->frame = setup.frames[static_cast<std::size_t>(i)];
      result->sequence = result->frame->sequence;
      result->timestamp_ns = result->frame->timestamp_ns;
      writer.value()->submit(std::move(result), RecordingWriter::Submit::WaitForRoom);
    }
    if (auto s = writer.value()->finish(); !s) {
      state.SkipWithError(s.message().c_str());
      return;
    }
    elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats = writer.value()->stats();
    std::filesystem::remove_all(directory);
  }
  state.counters["written_fps"] = static_cast<double>(stats.frames_written) / elapsed_s;
  state.counters["bytes_per_frame"] =
      stats.frames_written ? static_cast<double>(stats.bytes_written) / static_cast<double>(stats.frames_written) : 0.0;
}

}  // namespace

BENCHMARK(record_1392x1040_30fps_with_pipeline)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(writer_capacity_1392x1040)->Arg(0)->Arg(1)->Arg(3)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

BENCHMARK_MAIN();
