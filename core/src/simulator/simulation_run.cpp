#include "docksight/simulator/simulation_run.hpp"

#include <cmath>
#include <optional>

#include "docksight/io/sequence.hpp"
#include "docksight/simulator/exposure_motion.hpp"
#include "docksight/simulator/simulator.hpp"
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
  std::optional<SceneRenderer> renderer;
  try {
    renderer.emplace(camera, uuv);
  } catch (const std::exception& e) {  // e.g. no memory for a camera this large
    return Status::error(std::string("cannot set up the renderer: ") + e.what());
  }
  if (auto why = renderer->problem()) return Status::error(*why);
  if (Status effects = renderer->setImageEffects(options.image_effects); !effects) return effects;
  auto writer = SequenceWriter::create(options.out_directory, camera, uuv, options.into_non_empty_directory);
  if (!writer) return writer.status();
  SimulationRunSummary summary;

  const std::size_t total = scenario.value()->frameCount();
  for (std::size_t index = 0; index < total; ++index) {
    const auto sample = scenario.value()->sample(index);
    if (!sample) break;
    RenderRequest request;
    request.pose = sample->pose;
    request.conditions = sample->conditions;
    request.gain_db = options.gain_db;
    request.seed = options.scenario_options.seed;
    request.frame_index = index;
    request.timestamp_ns = sample->timestamp_ns;
    Result<Frame> frame = Status::error("no frame");
    try {
      request.exposure_us = options.exposure_us ? std::round(*options.exposure_us) : renderer->autoExposure_us(request);
      if (options.image_effects.motion_blur)
        request.end_pose = exposureEndPose(*scenario.value(), index, request.exposure_us);
      frame = renderer->render(request);
    } catch (const std::exception& e) {
      frame = Status::error(std::string("cannot be rendered: ") + e.what());
    }
    if (!frame) return Status::error("frame " + std::to_string(index) + ": " + frame.error());
    if (Status written = writer.value()->write(frame.value()); !written) return written;
    if (progress && !progress(index + 1, total)) {
      summary.stopped = index + 1 < total;
      break;
    }
  }
  if (Status finished = writer.value()->finish(); !finished) return finished;
  summary.frames_written = writer.value()->framesWritten();
  summary.directory = options.out_directory;
  return summary;
}

}  // namespace docksight::core
