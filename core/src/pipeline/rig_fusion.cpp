#include "docksight/pipeline/rig_fusion.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>

#include "solver_stage.hpp"

namespace docksight::core {

namespace {

// How far a tracker has got: the fused frame reports the furthest camera's state.
int progressOf(TrackerState state) {
  switch (state) {
    case TrackerState::Tracking: return 3;
    case TrackerState::Acquiring: return 2;
    case TrackerState::Lost: return 1;
    case TrackerState::Initializing: return 0;
  }
  return 0;
}

// The cameras' learned pixel noise factors, weighted by the sightings each gave.
double noiseFactorOf(const std::vector<FrameResult>& results) {
  double weighted = 0.0;
  double sightings = 0.0;
  for (const FrameResult& result : results) {
    if (!result.measurement || !result.measurement->valid || result.identities.empty()) continue;
    const double n = static_cast<double>(result.identities.size());
    weighted += n * result.measurement->pixel_noise_factor;
    sightings += n;
  }
  return sightings > 0.0 ? weighted / sightings : 1.0;
}

}  // namespace

RigFusion::RigFusion(CameraRig rig, UuvModel uuv, std::unique_ptr<PoseSolver> solver, std::string solver_id,
                     std::unique_ptr<PoseFilter> filter)
    : rig_(std::move(rig)),
      uuv_(std::move(uuv)),
      solver_(std::move(solver)),
      solver_id_(std::move(solver_id)),
      filter_(std::move(filter)) {}

void RigFusion::reset() {
  prior_.reset();
  was_tracking_ = false;
  if (filter_) filter_->reset();
}

Result<std::unique_ptr<RigFusion>> RigFusion::create(CameraRig rig, UuvModel uuv, std::unique_ptr<PoseSolver> solver,
                                                     std::string solver_id, std::unique_ptr<PoseFilter> filter) {
  if (rig.cameras.empty()) return Status::error("the rig has no camera");
  if (!solver) return Status::error("no pose solver for the rig");
  if (!solver->solvesMultiCamera())
    return Status::error("solver '" + solver_id + "' takes one camera; a rig needs a multi-camera solver (multi-camera)");
  return std::unique_ptr<RigFusion>(
      new RigFusion(std::move(rig), std::move(uuv), std::move(solver), std::move(solver_id), std::move(filter)));
}

Result<FrameResult> RigFusion::fuse(const std::vector<FrameResult>& results) {
  if (results.size() != rig_.cameras.size())
    return Status::error("the rig has " + std::to_string(rig_.cameras.size()) + " cameras, " +
                         std::to_string(results.size()) + " results were given");
  const FrameResult& first = results.front();
  for (std::size_t c = 1; c < results.size(); ++c) {
    const FrameResult& other = results[c];
    if (other.sequence != first.sequence || std::llabs(other.timestamp_ns - first.timestamp_ns) > kRigSameInstant_ns)
      return Status::error("camera '" + rig_.cameras[c].name + "': frame " + std::to_string(other.sequence) + " at " +
                           std::to_string(static_cast<double>(other.timestamp_ns) * 1e-9) + " s is not the instant of camera '" +
                           rig_.cameras[0].name + "' (frame " + std::to_string(first.sequence) + " at " +
                           std::to_string(static_cast<double>(first.timestamp_ns) * 1e-9) + " s)");
  }

  FrameResult fused;
  fused.frame = first.frame;
  fused.sequence = first.sequence;
  fused.timestamp_ns = first.timestamp_ns;
  fused.exposure_us = first.exposure_us;
  fused.gain_db = first.gain_db;
  fused.exposure_command_us = first.exposure_command_us;
  fused.gain_command_db = first.gain_command_db;
  fused.blob_area_px = first.blob_area_px;
  fused.exposure_band_low_px = first.exposure_band_low_px;
  fused.exposure_band_high_px = first.exposure_band_high_px;
  fused.single_frame = std::all_of(results.begin(), results.end(), [](const FrameResult& r) { return r.single_frame; });

  MultiCameraSolverInput input;
  input.uuv = &uuv_;
  input.prior = prior_;
  bool any_ambiguous_identity = false;
  int state_progress = -1;
  for (std::size_t c = 0; c < results.size(); ++c) {
    const FrameResult& result = results[c];
    const RigCamera& camera = rig_.cameras[c];
    const std::string prefix = camera.name + ".";
    if (progressOf(result.state) > state_progress) {
      state_progress = progressOf(result.state);
      fused.state = result.state;
    }
    const std::size_t offset = fused.detections.size();
    fused.detections.insert(fused.detections.end(), result.detections.begin(), result.detections.end());
    for (Track track : result.tracks) {
      if (track.detection_index >= 0) track.detection_index += static_cast<int>(offset);
      fused.tracks.push_back(std::move(track));
    }
    for (LedIdentity identity : result.identities) {
      any_ambiguous_identity = any_ambiguous_identity || identity.ambiguous;
      identity.detection_index += offset;
      fused.identities.push_back(std::move(identity));
    }
    for (const std::string& event : result.events) fused.events.push_back("camera '" + camera.name + "': " + event);
    if (!result.frame_problem.empty())
      fused.events.push_back("camera '" + camera.name + "': frame not used: " + result.frame_problem);
    for (const StageTiming& timing : result.timings) fused.timings.push_back({prefix + timing.stage, timing.duration_us});
    CameraSightings sightings{camera.name, &camera.camera, camera.mount, {}};
    if (!result.identities.empty()) sightings.correspondences = correspondencesFor(result.detections, result.identities);
    input.cameras.push_back(std::move(sightings));
  }

  prior_.reset();
  if (!fused.identities.empty()) solve(input, noiseFactorOf(results), any_ambiguous_identity, fused);
  const bool tracking = fused.state == TrackerState::Tracking && !fused.single_frame;
  if (filter_ && was_tracking_ && !tracking) filter_->reset();  // leaving Tracking: the history is stale
  was_tracking_ = tracking;
  if (filter_ && tracking) {
    const auto started = std::chrono::steady_clock::now();
    fused.estimate = filter_->update(fused.timestamp_ns, fused.measurement);
    fused.timings.push_back(
        {"rig.filter", std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count()});
  }
  return fused;
}

void RigFusion::solve(const MultiCameraSolverInput& input, double pixel_noise_factor, bool any_ambiguous_identity,
                      FrameResult& fused) {
  const auto started = std::chrono::steady_clock::now();
  auto solved = solver_->solveMultiCamera(input);
  const double solve_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count();
  fused.timings.push_back({"rig.solve", solve_us});
  if (!solved) {
    fused.events.push_back("rig solver " + solver_id_ + ": " + solved.error());
    return;
  }
  PoseSolution solution = std::move(solved).value();
  // As for one camera (SolverStage): identities the identifier could not tell from a symmetric
  // assignment give a pose its twin fits as well.
  if (solution.valid && !solution.ambiguous && any_ambiguous_identity) {
    solution.ambiguous = true;
    if (solution.message.empty())
      solution.message = "ambiguous identification: a symmetric assignment of the LEDs fits as well";
  }
  if (solution.valid && !solution.homing_only && !solution.ambiguous) prior_ = solution.pose;
  if (solution.valid) solution.pixel_noise_factor = pixel_noise_factor;
  fused.measurement = std::move(solution);
}

std::optional<GroundTruth> rigTruth(const CameraRig& rig, const std::vector<const GroundTruth*>& truths) {
  std::optional<GroundTruth> combined;
  for (std::size_t c = 0; c < truths.size() && c < rig.cameras.size(); ++c) {
    const GroundTruth* truth = truths[c];
    if (!truth) continue;
    if (!combined) {
      combined = *truth;
      combined->pose = poseInCommon(rig.cameras[c].mount, truth->pose);
      continue;
    }
    for (std::size_t i = 0; i < truth->leds.size() && i < combined->leds.size(); ++i) {
      if (combined->leds[i].visible || !truth->leds[i].visible) continue;
      combined->leds[i].visible = true;
      combined->leds[i].pixel = truth->leds[i].pixel;
    }
  }
  return combined;
}

}  // namespace docksight::core
