// Microseconds per frame of the "flashing" identifier (FlashingIdentifier::identify: one frame of
// every followed track into its history, every track's window decoded, the candidates named) in
// its steady state, windows full, for the five-LED vehicle and the eight-LED ring with bright/dim
// codes, plus tracks of clutter that show no code. The counter `named` says how many blobs it
// named in the last frame, so that a change can be compared for results as well as time.
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "docksight/io/model_files.hpp"
#include "flashing_identifier.hpp"

using namespace docksight;

namespace {

struct FrameTracks final {
  std::vector<core::Track> tracks;
  std::vector<core::Detection> detections;
};

// Track k < LEDs shows LED k's code; the others are clutter, seen every frame at one level.
FrameTracks frameAt(const core::UuvModel& uuv, long long frame, std::size_t clutter) {
  FrameTracks out;
  const std::size_t count = uuv.leds.size() + clutter;
  for (std::size_t k = 0; k < count; ++k) {
    const bool led = k < uuv.leds.size();
    const bool bright = !led || uuv.leds[k].isOnInFrame(frame);
    core::Track track;
    track.id = static_cast<int>(k) + 1;
    track.confirmed = true;
    track.detection_index = static_cast<int>(out.detections.size());
    core::Detection detection;
    detection.centroid_px = cv::Point2d(50.0 + 20.0 * static_cast<double>(k), 100.0);
    detection.area_px = bright ? 40.0 : 15.0;
    detection.mean_intensity = bright ? 200.0 : 110.0;
    out.detections.push_back(detection);
    out.tracks.push_back(track);
  }
  return out;
}

void identify(benchmark::State& state, const char* model) {
  auto uuv = core::loadUuvModel(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/" + model);
  if (!uuv) throw std::runtime_error(uuv.error());
  const auto clutter = static_cast<std::size_t>(state.range(0));
  // A whole code period of frames, replayed with advancing times so that every call is a new frame.
  const std::size_t period = uuv->leds.front().flash_code.size();
  std::vector<FrameTracks> frames;
  for (std::size_t f = 0; f < period; ++f) frames.push_back(frameAt(uuv.value(), static_cast<long long>(f), clutter));
  plugins::flashing::FlashingIdentifier identifier;
  core::Frame frame;
  frame.exposure_us = 1000.0;
  long long n = 0;
  std::size_t named = 0;
  const auto step = [&] {
    FrameTracks& tracks = frames[static_cast<std::size_t>(n) % period];
    frame.timestamp_ns = n * 100'000'000LL;
    core::IdentifierInput input;
    input.frame = &frame;
    input.detections = &tracks.detections;
    input.tracks = &tracks.tracks;
    input.followed_tracks = &tracks.tracks;
    input.uuv = &uuv.value();
    for (const auto& track : tracks.tracks) input.candidates.push_back(static_cast<std::size_t>(track.detection_index));
    auto result = identifier.identify(input);
    if (!result) throw std::runtime_error(result.error());
    named = result->size();
    ++n;
  };
  for (std::size_t warm = 0; warm < 3 * period; ++warm) step();
  for (auto _ : state) step();
  state.counters["named"] = static_cast<double>(named);
}

void vehicle(benchmark::State& state) { identify(state, "iver2-5led-flashing.json"); }
void ring(benchmark::State& state) { identify(state, "dock-ring-8white-flashing.json"); }

}  // namespace

BENCHMARK(vehicle)->Arg(0)->Arg(3)->Arg(10)->ArgName("clutter_tracks")->Unit(benchmark::kMicrosecond);
BENCHMARK(ring)->Arg(0)->Arg(8)->Arg(16)->ArgName("clutter_tracks")->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
