#include "docksight/simulator/simulation_run.hpp"

#include <cmath>
#include <optional>

#include "docksight/io/json_file.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/simulator/simulator.hpp"
#include "docksight/simulator/true_world.hpp"
#include "sensor_model.hpp"

namespace docksight::core {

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
  auto writer = SequenceWriter::create(options.out_directory, camera, uuv, options.into_non_empty_directory);
  if (!writer) return writer.status();
  SimulationRunSummary summary;

  const std::size_t total = scenario.value()->frameCount();
  for (std::size_t index = 0; index < total; ++index) {
    const auto sample = scenario.value()->sample(index);
    if (!sample) break;
    RenderRequest request;
    request.pose = options.error_budget
                       ? vibratedPose(sample->pose, *options.error_budget, options.world_seed, index)
                       : sample->pose;
    request.conditions = sample->conditions;
    request.gain_db = options.gain_db;
    request.seed = options.scenario_options.seed;
    request.frame_index = index;
    request.timestamp_ns = sample->timestamp_ns;
    Result<Frame> frame = Status::error("no frame");
    try {
      request.exposure_us = options.exposure_us ? std::round(*options.exposure_us) : renderer->autoExposure_us(request);
      frame = renderer->render(request);
    } catch (const std::exception& e) {
      frame = Status::error(std::string("cannot be rendered: ") + e.what());
    }
    if (!frame) return Status::error("frame " + std::to_string(index) + ": " + frame.error());
    if (options.error_budget && frame.value().truth) {
      // truth.csv states the reference pose (un-vibrated, with the survey's error) beside the
      // LED pixels where the blobs really were rendered.
      auto stated = std::make_shared<GroundTruth>(*frame.value().truth);
      stated->pose = referenceTruthPose(sample->pose, *options.error_budget, options.world_seed);
      frame.value().truth = std::move(stated);
    }
    if (Status written = writer.value()->write(frame.value()); !written) return written;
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
