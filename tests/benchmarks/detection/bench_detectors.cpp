// Detector speed at the report's camera sizes (1392x1040 and 696x520), on one core: each
// detector alone, both plus fusion, ROI mode with five windows, and beside them the plain
// OpenCV chains of the same steps (the reference a user would write). Figures are printed,
// never asserted.
#include <benchmark/benchmark.h>

#include <stdexcept>

#include <opencv2/core.hpp>

#include "benchmark_scene.hpp"
#include "colour_scene.hpp"
#include "docksight/config.hpp"
#include "docksight/detection/scene_scale.hpp"
#include "docksight/detection/fusion.hpp"
#include "gradient_detector.hpp"
#include "reference_chain.hpp"
#include "synthetic_scene.hpp"
#include "threshold_detector.hpp"

using namespace docksight::core;
using namespace docksight::testing;
using docksight::plugins::gradient::GradientDetector;
using docksight::plugins::threshold::ThresholdDetector;

namespace {

// The shared benchmark scene (benchmark_scene.hpp), rendered once per width.
struct BenchFrame {
  Frame frame;
  std::vector<cv::Rect> windows;
};

const BenchFrame& benchFrame(int width) {
  static std::map<int, BenchFrame> frames;
  auto it = frames.find(width);
  if (it != frames.end()) return it->second;
  BenchFrame bench;
  bench.frame.image = render(benchmarkScene(width));
  bench.frame.significant_bits = 8;
  bench.windows = benchmarkWindows(width);
  return frames.emplace(width, std::move(bench)).first->second;
}

// The same scene as a 12-bit camera delivers it (16-bit words, levels times 16).
const Frame& benchFrame12Bit(int width) {
  static std::map<int, Frame> frames;
  auto it = frames.find(width);
  if (it != frames.end()) return it->second;
  Frame frame;
  benchFrame(width).frame.image.convertTo(frame.image, CV_16U, 16.0);
  frame.significant_bits = 12;
  return frames.emplace(width, std::move(frame)).first->second;
}

void setSingleCore() { cv::setNumThreads(1); }

// A colour camera's frame of eight blue LEDs with saturated cores and wide halos on
// green-brown water, a lit white surface behind them (colour_scene.hpp), 8-bit BGR, with the
// camera (same field of view as the pool camera) and a blue-LED model, so that `auto` takes
// the blue-contrast channel.
struct ColourBench {
  Frame frame;
  CameraModel camera;
  UuvModel uuv;
};

const ColourBench& colourBench(int width) {
  static std::map<int, ColourBench> benches;
  auto it = benches.find(width);
  if (it != benches.end()) return it->second;
  ColourBench bench;
  ColourScene scene;
  scene.size = {width, static_cast<int>(std::lround(width * 1040.0 / 1392.0))};
  const double focal_px = 700.0 * width / 720.0;
  scene.leds = ledRing(scene.size, 8, focal_px / 700.0);
  const double s = focal_px / 700.0;
  scene.surfaces = {{cv::Rect(static_cast<int>(scene.size.width / 2 - 60 * s), static_cast<int>(scene.size.height / 2 - 40 * s),
                              static_cast<int>(120 * s), static_cast<int>(80 * s)), 320.0}};
  bench.frame.image = renderColour(scene);
  bench.frame.significant_bits = 8;
  bench.camera = CameraModel(scene.size.width, scene.size.height, scene.size.width / 2.0, scene.size.height / 2.0,
                             focal_px, focal_px);
  bench.camera.pixel_format = PixelFormat::Bgr8;
  for (int i = 0; i < 8; ++i) {
    Led led;
    led.id = "ring" + std::to_string(i);
    led.colour = LedColour::Blue;
    bench.uuv.leds.push_back(led);
  }
  return benches.emplace(width, std::move(bench)).first->second;
}

// The values the shipped configuration (resources/config/default.json) gives a detector:
// channel `auto` (here the blue contrast) and the line and peak rules on, as the command line
// and the console run them. The schema's defaults would read the frame as luminance.
template <typename Detector>
void applyShippedParameters(Detector& detector, const std::string& owner, const ParameterSchema& schema) {
  const auto configuration = loadDefaultConfiguration();
  if (!configuration) throw std::runtime_error(configuration.error());
  const auto values = ownerValues(configuration.value(), owner, schema);
  if (!values) throw std::runtime_error(values.error());
  const Status applied = detector.setParameters(values.value());
  if (!applied.isOk()) throw std::runtime_error(applied.message());
}

void applyShippedParameters(ThresholdDetector& detector) {
  applyShippedParameters(detector, "threshold", docksight::plugins::threshold::thresholdParameterBinder().schema());
}
void applyShippedParameters(GradientDetector& detector) {
  applyShippedParameters(detector, "gradient", docksight::plugins::gradient::gradientParameterBinder().schema());
}

template <typename Detector>
void runColourAlone(benchmark::State& state, const ColourBench& bench) {
  cv::setNumThreads(1);
  Detector detector;
  applyShippedParameters(detector);
  DetectorInput input;
  input.frame = &bench.frame;
  input.camera = &bench.camera;
  input.uuv = &bench.uuv;
  std::size_t found = 0;
  for (auto _ : state) {
    auto detections = detector.detect(input);
    found = detections.isOk() ? detections->size() : 0;
    benchmark::DoNotOptimize(found);
  }
  state.counters["candidates"] = static_cast<double>(found);
}

// One detector alone on one frame, full-frame scans.
template <typename Detector>
void runAlone(benchmark::State& state, const Frame& frame) {
  setSingleCore();
  Detector detector;
  DetectorInput input;
  input.frame = &frame;
  std::size_t found = 0;
  for (auto _ : state) {
    auto detections = detector.detect(input);
    found = detections.isOk() ? detections->size() : 0;
    benchmark::DoNotOptimize(found);
  }
  state.counters["candidates"] = static_cast<double>(found);
}

int widthOf(const benchmark::State& state) { return static_cast<int>(state.range(0)); }

void BM_Threshold(benchmark::State& state) { runAlone<ThresholdDetector>(state, benchFrame(widthOf(state)).frame); }
void BM_Gradient(benchmark::State& state) { runAlone<GradientDetector>(state, benchFrame(widthOf(state)).frame); }
void BM_Threshold_12Bit(benchmark::State& state) { runAlone<ThresholdDetector>(state, benchFrame12Bit(widthOf(state))); }
void BM_Gradient_12Bit(benchmark::State& state) { runAlone<GradientDetector>(state, benchFrame12Bit(widthOf(state))); }

void runBoth(benchmark::State& state, bool windows) {
  setSingleCore();
  const BenchFrame& bench = benchFrame(static_cast<int>(state.range(0)));
  ThresholdDetector threshold;
  GradientDetector gradient;
  ParameterSet never;
  never.set("full_scan_interval_frames", std::int64_t{0});
  (void)threshold.setParameters(never);
  (void)gradient.setParameters(never);
  DetectorInput input;
  input.frame = &bench.frame;
  if (windows) {
    // One full scan gives the thresholds the window scans reuse.
    (void)threshold.detect(input);
    (void)gradient.detect(input);
    input.regions_of_interest = bench.windows;
  }
  const FusionParameters fusion = fusionParameterBinder().defaults();
  std::size_t fused_count = 0;
  for (auto _ : state) {
    auto a = threshold.detect(input);
    auto b = gradient.detect(input);
    std::vector<Detection> candidates = a.value();
    candidates.insert(candidates.end(), b->begin(), b->end());
    const auto fused = fuseDetections(std::move(candidates), fusion);
    fused_count = fused.size();
    benchmark::DoNotOptimize(fused_count);
  }
  state.counters["fused"] = static_cast<double>(fused_count);
}

void BM_BothPlusFusion(benchmark::State& state) { runBoth(state, false); }
void BM_BothPlusFusion_FiveWindows(benchmark::State& state) { runBoth(state, true); }

void BM_Threshold_BlueBgr(benchmark::State& state) {
  runColourAlone<ThresholdDetector>(state, colourBench(static_cast<int>(state.range(0))));
}
void BM_Gradient_BlueBgr(benchmark::State& state) {
  runColourAlone<GradientDetector>(state, colourBench(static_cast<int>(state.range(0))));
}

// Both detectors in the blue-contrast channel plus fusion (shipped parameters, defaults for
// fusion as elsewhere here): the pool camera's path.
void BM_BothPlusFusion_BlueBgr(benchmark::State& state) {
  setSingleCore();
  const ColourBench& bench = colourBench(static_cast<int>(state.range(0)));
  ThresholdDetector threshold;
  GradientDetector gradient;
  applyShippedParameters(threshold);
  applyShippedParameters(gradient);
  DetectorInput input;
  input.frame = &bench.frame;
  input.camera = &bench.camera;
  input.uuv = &bench.uuv;
  const FusionParameters fusion = fusionParameterBinder().defaults();
  const double scale = sceneScale(&bench.camera);
  std::size_t fused_count = 0;
  for (auto _ : state) {
    auto a = threshold.detect(input);
    auto b = gradient.detect(input);
    std::vector<Detection> candidates = a.value();
    candidates.insert(candidates.end(), b->begin(), b->end());
    const auto fused = fuseDetections(std::move(candidates), fusion, scale);
    fused_count = fused.size();
    benchmark::DoNotOptimize(fused_count);
  }
  state.counters["fused"] = static_cast<double>(fused_count);
}

// The plain chains: what a user would write with OpenCV for the same steps.
void BM_Reference_Threshold(benchmark::State& state) {
  setSingleCore();
  const BenchFrame& bench = benchFrame(static_cast<int>(state.range(0)));
  std::size_t found = 0;
  for (auto _ : state) {
    const int t = referencePercentile(bench.frame.image, cv::Mat(), 99.9);
    found = referenceBlobs(bench.frame.image, t, cv::Mat(), {}).size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["candidates"] = static_cast<double>(found);
}

void BM_Reference_Gradient(benchmark::State& state) {
  setSingleCore();
  const BenchFrame& bench = benchFrame(static_cast<int>(state.range(0)));
  std::size_t found = 0;
  for (auto _ : state) {
    const cv::Mat blurred = referenceGradient(bench.frame.image, 5, 0.125, 3);
    const int t = std::max(referencePercentile(blurred, cv::Mat(), 99.0), 26);
    found = referenceBlobs(blurred, t, cv::Mat(), {}).size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["candidates"] = static_cast<double>(found);
}

// The gradient image alone: the fused pass against Sobel + convertScaleAbs + add.
void BM_GradientImage_Fused(benchmark::State& state) {
  const BenchFrame& bench = benchFrame(static_cast<int>(state.range(0)));
  docksight::plugins::gradient::GradientImage gradient;
  cv::Mat out(bench.frame.image.size(), CV_8UC1);
  for (auto _ : state) {
    gradient.compute(bench.frame.image, cv::Rect(0, 0, out.cols, out.rows), 5, 0.125, out);
    benchmark::ClobberMemory();
  }
}

// The blurred gradient image (Sobel, |dx| + |dy|, 3 x 3 box blur) in one fused pass.
void BM_BlurredGradient_Fused(benchmark::State& state) {
  const BenchFrame& bench = benchFrame(static_cast<int>(state.range(0)));
  docksight::plugins::gradient::GradientImage gradient;
  cv::Mat out(bench.frame.image.size(), CV_8UC1);
  for (auto _ : state) {
    gradient.computeBlurred(bench.frame.image, cv::Rect(0, 0, out.cols, out.rows), 5, 0.125, 3, out);
    benchmark::ClobberMemory();
  }
}

}  // namespace

BENCHMARK(BM_Threshold)->Arg(1392)->Arg(696)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Gradient)->Arg(1392)->Arg(696)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Threshold_12Bit)->Arg(1392)->Arg(696)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Gradient_12Bit)->Arg(1392)->Arg(696)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BothPlusFusion)->Arg(1392)->Arg(696)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BothPlusFusion_FiveWindows)->Arg(1392)->Arg(696)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Threshold_BlueBgr)->Arg(1392)->Arg(720)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Gradient_BlueBgr)->Arg(1392)->Arg(720)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BothPlusFusion_BlueBgr)->Arg(1392)->Arg(720)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reference_Threshold)->Arg(1392)->Arg(696)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reference_Gradient)->Arg(1392)->Arg(696)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GradientImage_Fused)->Arg(1392)->Arg(696)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BlurredGradient_Fused)->Arg(1392)->Arg(696)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
