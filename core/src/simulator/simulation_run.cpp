#include "docksight/simulator/simulation_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "docksight/io/json_file.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/pose/camera_rig.hpp"
#include "docksight/simulator/exposure_motion.hpp"
#include "docksight/simulator/simulator.hpp"
#include "docksight/simulator/true_world.hpp"
#include "sensor_model.hpp"

namespace docksight::core {

namespace {

// What a camera does with an exposure command: clamp to its limits, whole microseconds.
double clampedExposure_us(double exposure_us) {
  return std::round(std::clamp(exposure_us, SceneRenderer::kMinExposure_us, SceneRenderer::kMaxExposure_us));
}

bool samePose(const Pose& a, const Pose& b) {
  return a.position_m == b.position_m && a.roll_rad == b.roll_rad && a.pitch_rad == b.pitch_rad &&
         a.yaw_rad == b.yaw_rad;
}

}  // namespace

Result<SimulationRunSummary> runSimulation(const SimulationRunOptions& options, const CameraModel& camera,
                                           const UuvModel& uuv,
                                           const std::function<bool(std::size_t, std::size_t)>& progress) {
  if (options.out_directory.empty()) return Status::error("no output directory given");
  if (options.exposure_us && !(std::isfinite(*options.exposure_us) && *options.exposure_us >= SceneRenderer::kMinExposure_us &&
                               *options.exposure_us <= SceneRenderer::kMaxExposure_us)) {
    return Status::error("exposure must be between 1 us and 2000000 us");
  }
  if (!(std::isfinite(options.gain_db) && options.gain_db >= 0.0 && options.gain_db <= simulator::kMaxGain_db))
    return Status::error("gain must be between 0 and " + shortNumber(simulator::kMaxGain_db) + " dB, got " +
                         shortNumber(options.gain_db));
  if (!options.exposure_us && !options.exposure_schedule && options.exposure_feedback &&
      !(std::isfinite(options.initial_exposure_us) && options.initial_exposure_us > 0.0))
    return Status::error("the initial exposure must be a positive number of microseconds");
  if (options.settle_frames < 0 || options.settle_frames > 1000)
    return Status::error("settle frames must be from 0 to 1000, got " + std::to_string(options.settle_frames));
  auto scenario = makeScenario(options.scenario, options.scenario_options);
  if (!scenario) return scenario.status();
  // What is rendered: the given models, or a true world drawn from the budget around them.
  TrueWorld world{camera, uuv, {}};
  if (options.error_budget) {
    if (auto why = camera.validate()) return Status::error("camera model: " + *why);
    if (auto why = uuv.validate()) return Status::error("UUV model: " + *why);
    auto drawn = drawTrueWorld(camera, uuv, *options.error_budget, options.world_seed);
    if (!drawn) return drawn.status();
    world = std::move(drawn).value();
  }
  std::optional<SceneRenderer> renderer;
  try {
    renderer.emplace(world.camera, world.uuv);
  } catch (const std::exception& e) {  // e.g. no memory for a camera this large
    return Status::error(std::string("cannot set up the renderer: ") + e.what());
  }
  if (auto why = renderer->problem()) return Status::error(*why);
  if (Status effects = renderer->setImageEffects(options.image_effects); !effects) return effects;
  auto writer = SequenceWriter::create(options.out_directory, camera, uuv, options.into_non_empty_directory);
  if (!writer) return writer.status();
  SimulationRunSummary summary;

  const std::size_t total = scenario.value()->frameCount();
  const bool by_operator = !options.exposure_us && !options.exposure_schedule && options.operator_exposure;
  if (by_operator && !scenario.value()->operatorReference(0))
    return Status::error("the " + options.scenario + " scenario has no operator to set the exposure");
  const bool closed_loop = !options.exposure_us && !options.exposure_schedule && !by_operator && options.exposure_feedback;
  // The operator's exposure for the reference last seen: one setting, one exposure.
  std::optional<Pose> operator_reference_pose;
  double operator_exposure_us = 0.0;
  double loop_exposure_us = clampedExposure_us(options.initial_exposure_us);
  // The feedback sees its own continuous clock and frame count: settling frames are frames it
  // takes, though the sequence does not keep them.
  std::uint64_t feedback_frames = 0;
  const double frame_period_s = 1.0 / options.scenario_options.frame_rate_hz;
  const auto feed = [&](const Frame& frame) {
    Frame seen = frame;
    seen.sequence = feedback_frames;
    seen.timestamp_ns = static_cast<std::int64_t>(std::llround(static_cast<double>(feedback_frames) * frame_period_s * 1e9));
    ++feedback_frames;
    // A camera taking frames at the scenario's rate exposes no longer than a frame period.
    if (const auto next = options.exposure_feedback(seen))
      loop_exposure_us = clampedExposure_us(std::min(*next, frame_period_s * 1e6));
  };
  // A rig camera sees every pose of the scenario's (common) frame through its mount.
  const auto seen = [&](const Pose& common) { return options.camera_mount ? poseInCamera(*options.camera_mount, common) : common; };
  std::optional<Pose> previous_pose;
  for (std::size_t index = 0; index < total; ++index) {
    const auto sample = scenario.value()->sample(index);
    if (!sample) break;
    RenderRequest request;
    request.pose = seen(options.error_budget
                            ? vibratedPose(sample->pose, *options.error_budget, options.world_seed, index)
                            : sample->pose);
    request.conditions = coveredAt(options.lens_covered, static_cast<double>(sample->timestamp_ns) * 1e-9)
                             ? coveredConditions(sample->conditions)
                             : sample->conditions;
    request.gain_db = options.gain_db;
    request.seed = options.noise_seed.value_or(options.scenario_options.seed);
    request.frame_index = index;
    request.timestamp_ns = sample->timestamp_ns;
    Result<Frame> frame = Status::error("no frame");
    try {
      if (closed_loop && options.settle_frames > 0 && scenario.value()->holdsPoses() &&
          !(previous_pose && samePose(*previous_pose, sample->pose))) {
        for (int settle = 0; settle < options.settle_frames; ++settle) {
          RenderRequest settling = request;
          settling.exposure_us = loop_exposure_us;
          // Its own noise: a frame the camera took before the recorded one.
          settling.frame_index = total + feedback_frames;
          auto settled = renderer->render(settling);
          if (!settled) return Status::error("frame " + std::to_string(index) + " (settling): " + settled.error());
          feed(settled.value());
        }
      }
      if (options.exposure_us) request.exposure_us = std::round(*options.exposure_us);
      else if (options.exposure_schedule) request.exposure_us = std::round(options.exposure_schedule->exposureAt_us(index));
      else if (by_operator) {
        const auto reference = scenario.value()->operatorReference(index);
        if (!reference) return Status::error("frame " + std::to_string(index) + ": the scenario's operator has no view");
        if (!operator_reference_pose || !samePose(*operator_reference_pose, reference->pose) ||
            reference->conditions.depth_m != request.conditions.depth_m) {
          RenderRequest nominal = request;
          nominal.pose = seen(reference->pose);
          nominal.conditions = reference->conditions;
          operator_exposure_us = std::round(renderer->autoExposure_us(nominal));
          operator_reference_pose = reference->pose;
        }
        request.exposure_us = operator_exposure_us;
      } else if (closed_loop) request.exposure_us = loop_exposure_us;
      else request.exposure_us = renderer->autoExposure_us(request);
      if (options.image_effects.motion_blur)
        if (const auto end = exposureEndPose(*scenario.value(), index, request.exposure_us)) request.end_pose = seen(*end);
      frame = renderer->render(request);
    } catch (const std::exception& e) {
      frame = Status::error(std::string("cannot be rendered: ") + e.what());
    }
    if (!frame) return Status::error("frame " + std::to_string(index) + ": " + frame.error());
    if (options.error_budget && frame.value().truth) {
      // truth.csv states the reference pose (un-vibrated, with the survey's error) beside the
      // LED pixels where the blobs really were rendered.
      auto stated = std::make_shared<GroundTruth>(*frame.value().truth);
      stated->pose = seen(referenceTruthPose(sample->pose, *options.error_budget, options.world_seed));
      frame.value().truth = std::move(stated);
    }
    if (Status written = writer.value()->write(frame.value()); !written) return written;
    if (closed_loop) {
      try {
        feed(frame.value());
      } catch (const std::exception& e) {
        return Status::error("frame " + std::to_string(index) + ": the exposure feedback failed: " + e.what());
      }
    }
    previous_pose = sample->pose;
    // truth-camera.json takes the frames' pixel format, as camera.json does.
    if (const auto format = pixelFormatOf(frame.value().image)) world.camera.pixel_format = *format;
    if (progress && !progress(index + 1, total)) {
      summary.stopped = index + 1 < total;
      break;
    }
  }
  // Before frames.csv appears, so that no sequence lacks the models it was rendered with.
  if (options.error_budget) {
    const std::string directory = options.out_directory + "/";
    if (Status s = saveCameraModel(directory + kTruthCameraFile, world.camera); !s) return s;
    if (Status s = saveUuvModel(directory + kTruthUuvFile, world.uuv); !s) return s;
    if (Status s = writeJsonAtomically(directory + kErrorBudgetRecordFile,
                                       trueWorldRecord(*options.error_budget, options.error_budget_source,
                                                       options.world_seed, world, uuv));
        !s)
      return s;
  }
  if (Status finished = writer.value()->finish(); !finished) return finished;
  summary.frames_written = writer.value()->framesWritten();
  summary.directory = options.out_directory;
  return summary;
}

}  // namespace docksight::core
