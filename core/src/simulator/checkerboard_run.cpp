#include "docksight/simulator/checkerboard_run.hpp"

#include <cmath>
#include <filesystem>

#include "docksight/io/csv.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/simulator/checkerboard_renderer.hpp"
#include "docksight/simulator/simulator.hpp"
#include "docksight/units.hpp"
#include "sensor_model.hpp"

namespace docksight::core {

namespace fs = std::filesystem;

std::vector<std::string> boardTruthColumns(const CheckerboardPattern& pattern) {
  std::vector<std::string> columns{"frame", "x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg"};
  for (int i = 0; i < pattern.cornerCount(); ++i) {
    columns.push_back("c" + std::to_string(i) + "_u_px");
    columns.push_back("c" + std::to_string(i) + "_v_px");
  }
  return columns;
}

Result<SimulationRunSummary> runCheckerboardSimulation(const CheckerboardRunOptions& options, const CameraModel& camera,
                                                       const UuvModel& uuv,
                                                       const std::function<bool(std::size_t, std::size_t)>& progress) {
  if (options.out_directory.empty()) return Status::error("no output directory given");
  if (auto why = options.pattern.validate()) return Status::error("checkerboard: " + *why);
  if (options.exposure_us && !(std::isfinite(*options.exposure_us) && *options.exposure_us >= SceneRenderer::kMinExposure_us &&
                               *options.exposure_us <= SceneRenderer::kMaxExposure_us))
    return Status::error("exposure must be between 1 us and 2000000 us");
  if (!(std::isfinite(options.gain_db) && options.gain_db >= 0.0 && options.gain_db <= simulator::kMaxGain_db))
    return Status::error("gain must be between 0 and " + shortNumber(simulator::kMaxGain_db) + " dB, got " +
                         shortNumber(options.gain_db));
  if (!(std::isfinite(options.frame_rate_hz) && options.frame_rate_hz > 0.0 && options.frame_rate_hz <= 1000.0))
    return Status::error("frame rate must be above 0 and at most 1000 Hz");
  if (options.depth_m && !(std::isfinite(*options.depth_m) && *options.depth_m >= 0.0 && *options.depth_m <= 1000.0))
    return Status::error("depth must be 0 to 1000 m, got " + shortNumber(*options.depth_m));
  const std::size_t count = options.frames == 0 ? kDefaultCheckerboardFrames : options.frames;
  constexpr std::size_t kMaxFrames = 100000;  // a calibration needs tens of views, not millions
  if (count > kMaxFrames) return Status::error("a checkerboard run has at most " + std::to_string(kMaxFrames) + " frames");

  CheckerboardRenderer renderer(camera, options.pattern);
  if (auto why = renderer.problem()) return Status::error(*why);
  auto poses = checkerboardPoses(camera, options.pattern, count, options.seed, options.pose_limits);
  if (!poses) return poses.status();

  auto writer = SequenceWriter::create(options.out_directory, camera, uuv, options.into_non_empty_directory);
  if (!writer) return writer.status();
  if (Status saved = saveCheckerboardPattern((fs::path(options.out_directory) / "board.json").string(), options.pattern);
      !saved)
    return saved;
  auto truth = CsvWriter::create((fs::path(options.out_directory) / "board_truth.csv").string(),
                                 boardTruthColumns(options.pattern));
  if (!truth) return truth.status();

  SceneConditions conditions;
  conditions.depth_m = options.depth_m.value_or(kCheckerboardDepth_m);
  conditions.attenuation_per_m = kCheckerboardAttenuation_per_m;
  conditions.noise = options.noise;
  conditions.leds_enabled = false;  // no UUV in this scene

  SimulationRunSummary summary;
  for (std::size_t index = 0; index < count; ++index) {
    CheckerboardRenderRequest request;
    request.board_pose = poses.value()[index];
    request.conditions = conditions;
    request.gain_db = options.gain_db;
    request.seed = options.seed;
    request.frame_index = index;
    request.timestamp_ns = std::llround(static_cast<double>(index) / options.frame_rate_hz * 1e9);
    Result<Frame> frame = Status::error("no frame");
    try {
      request.exposure_us = options.exposure_us ? std::round(*options.exposure_us) : renderer.autoExposure_us(request);
      frame = renderer.render(request);
    } catch (const std::exception& e) {  // e.g. no memory for the frame
      frame = Status::error(std::string("cannot be rendered: ") + e.what());
    }
    if (!frame) return Status::error("frame " + std::to_string(index) + ": " + frame.error());
    if (Status written = writer.value()->write(frame.value()); !written) return written;

    const Pose& pose = request.board_pose;
    std::vector<std::string> row{std::to_string(index),
                                 formatNumber(pose.position_m.x(), 6),
                                 formatNumber(pose.position_m.y(), 6),
                                 formatNumber(pose.position_m.z(), 6),
                                 formatNumber(radToDeg(pose.roll_rad), 6),
                                 formatNumber(radToDeg(pose.pitch_rad), 6),
                                 formatNumber(radToDeg(pose.yaw_rad), 6)};
    for (const auto& pixel : renderer.cornerPixels(pose)) {
      row.push_back(pixel ? formatNumber(pixel->x(), 4) : "nan");
      row.push_back(pixel ? formatNumber(pixel->y(), 4) : "nan");
    }
    if (Status written = truth.value()->writeRow(row); !written) return written;
    if (progress && !progress(index + 1, count)) {
      summary.stopped = index + 1 < count;
      break;
    }
  }
  // The board's truth is in place before frames.csv makes the directory a sequence.
  if (Status finished = truth.value()->finish(); !finished) return finished;
  if (Status finished = writer.value()->finish(); !finished) return finished;
  summary.frames_written = writer.value()->framesWritten();
  summary.directory = options.out_directory;
  return summary;
}

}  // namespace docksight::core
