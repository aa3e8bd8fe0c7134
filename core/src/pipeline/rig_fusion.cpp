#include "docksight/pipeline/rig_fusion.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <limits>

#include "docksight/io/csv.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "docksight/pose/reprojection.hpp"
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

std::size_t sightingsOf(const MultiCameraSolverInput& input) {
  std::size_t n = 0;
  for (const CameraSightings& camera : input.cameras) n += camera.correspondences.size();
  return n;
}

// A camera's own pose it can vouch for: valid, from four or more LEDs, not a guess.
bool ownPoseVouches(const FrameResult& result) {
  const auto& own = result.measurement;
  return own && own->valid && !own->homing_only && !own->ambiguous && own->n_leds >= 4;
}

void invalidate(FrameResult& fused, const std::string& why) {
  fused.measurement->valid = false;
  fused.measurement->message = why;
  fused.events.push_back("rig: " + why);
}

}  // namespace

RigFusion::RigFusion(CameraRig rig, UuvModel uuv, std::unique_ptr<PoseSolver> solver, std::string solver_id,
                     std::unique_ptr<PoseFilter> filter, PipelineSettings settings)
    : rig_(std::move(rig)),
      uuv_(std::move(uuv)),
      solver_(std::move(solver)),
      solver_id_(std::move(solver_id)),
      filter_(std::move(filter)),
      settings_(settings) {}

void RigFusion::reset() {
  prior_.reset();
  last_pose_.reset();
  anchor_.reset();
  filtering_ = false;
  if (filter_) filter_->reset();
}

Result<std::unique_ptr<RigFusion>> RigFusion::create(CameraRig rig, UuvModel uuv, std::unique_ptr<PoseSolver> solver,
                                                     std::string solver_id, std::unique_ptr<PoseFilter> filter,
                                                     PipelineSettings settings) {
  if (rig.cameras.empty()) return Status::error("the rig has no camera");
  if (!solver) return Status::error("no pose solver for the rig");
  if (!solver->solvesMultiCamera())
    return Status::error("solver '" + solver_id + "' takes one camera; a rig needs a multi-camera solver (multi-camera)");
  return std::unique_ptr<RigFusion>(new RigFusion(std::move(rig), std::move(uuv), std::move(solver),
                                                  std::move(solver_id), std::move(filter), settings));
}

std::optional<PoseSolution> RigFusion::solve(const MultiCameraSolverInput& input, FrameResult& fused) {
  const auto started = std::chrono::steady_clock::now();
  auto solved = solver_->solveMultiCamera(input);
  fused.timings.push_back(
      {"rig.solve", std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count()});
  if (!solved) {
    fused.events.push_back("rig solver " + solver_id_ + ": " + solved.error());
    return std::nullopt;
  }
  return std::move(solved).value();
}

std::optional<std::size_t> RigFusion::disagreeingCamera(const MultiCameraSolverInput& input,
                                                        const std::vector<FrameResult>& results,
                                                        const Pose& joint) const {
  if (!(settings_.rig_max_misfit_increase_px > 0.0)) return std::nullopt;
  std::optional<std::size_t> worst;
  double worst_increase_px = settings_.rig_max_misfit_increase_px;
  for (std::size_t c = 0; c < input.cameras.size(); ++c) {
    const CameraSightings& camera = input.cameras[c];
    if (camera.correspondences.size() < 4 || !ownPoseVouches(results[c])) continue;
    auto observations = preparePoseObservations({camera.camera, &uuv_, camera.correspondences, std::nullopt});
    if (!observations) continue;
    const auto joint_rms_px = reprojectionRms_px(*camera.camera, observations.value(), poseInCamera(camera.mount, joint));
    const double increase_px = joint_rms_px ? *joint_rms_px - results[c].measurement->reprojection_rms_px
                                            : std::numeric_limits<double>::infinity();
    if (increase_px > worst_increase_px) {
      worst_increase_px = increase_px;
      worst = c;
    }
  }
  return worst;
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
                           std::to_string(static_cast<double>(other.timestamp_ns) * 1e-9) +
                           " s is not the instant of camera '" + rig_.cameras[0].name + "' (frame " +
                           std::to_string(first.sequence) + " at " +
                           std::to_string(static_cast<double>(first.timestamp_ns) * 1e-9) + " s)");
  }
  const double time_s = static_cast<double>(first.timestamp_ns) * 1e-9;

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
  std::vector<std::vector<LedIdentity>> identities_by_camera(results.size());
  int state_progress = -1;
  for (std::size_t c = 0; c < results.size(); ++c) {
    const FrameResult& result = results[c];
    const RigCamera& camera = rig_.cameras[c];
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
    for (const std::string& event : result.events) fused.events.push_back("camera '" + camera.name + "': " + event);
    if (!result.frame_problem.empty())
      fused.events.push_back("camera '" + camera.name + "': frame not used: " + result.frame_problem);
    for (const StageTiming& timing : result.timings) fused.timings.push_back({camera.name + "." + timing.stage, timing.duration_us});
    CameraSightings sightings{camera.name, &camera.camera, camera.mount, {}};
    // Three or more LEDs that the camera's own solver refused are not the rig's to use: its
    // check saw a wrong root or identity the rig's solve could fit just as well.
    const bool refused = result.identities.size() >= 3 && result.measurement && !result.measurement->valid;
    if (refused) {
      fused.events.push_back("rig: camera '" + camera.name + "''s " + std::to_string(result.identities.size()) +
                             " LEDs are not used: its own pose refused them (" + result.measurement->message + ")");
    } else if (!result.identities.empty()) {
      sightings.correspondences = correspondencesFor(result.detections, result.identities);
      for (LedIdentity identity : result.identities) {
        identity.detection_index += offset;
        identities_by_camera[c].push_back(std::move(identity));
      }
    }
    input.cameras.push_back(std::move(sightings));
  }

  prior_.reset();
  std::optional<PoseSolution> solution;
  if (sightingsOf(input) > 0) solution = solve(input, fused);
  // Why the cameras seem to see different UUVs: at least one identified wrongly (four coplanar
  // fins also fit their mirror image), so that one camera's LEDs fit the joint pose much worse
  // than its own, or no joint pose fits them all.
  std::string disagreement;
  std::size_t cameras_seeing = 0;
  for (const CameraSightings& camera : input.cameras) cameras_seeing += camera.correspondences.empty() ? 0 : 1;
  if (solution && solution->valid && !solution->homing_only) {
    if (const auto camera = disagreeingCamera(input, results, solution->pose))
      disagreement = "camera '" + rig_.cameras[*camera].name + "''s LEDs fit the joint pose much worse than its own pose";
  } else if (cameras_seeing >= 2 && std::any_of(results.begin(), results.end(), ownPoseVouches)) {
    disagreement = solution ? solution->message : std::string("no joint pose");
  }
  if (!disagreement.empty()) {
    // The camera whose own pose rests on the most LEDs is believed, alone, when it is the only
    // one with that many and near the rig's last pose; otherwise nothing tells them apart.
    std::optional<std::size_t> best;
    std::size_t best_leds = 0;
    bool tied = false;
    for (std::size_t c = 0; c < results.size(); ++c) {
      const std::size_t leds = input.cameras[c].correspondences.size();
      if (leds < 4 || !ownPoseVouches(results[c]) || leds < best_leds) continue;
      tied = leds == best_leds;
      best = c;
      best_leds = leds;
    }
    std::string refusal;
    if (!best || tied) {
      refusal = "no camera's own pose rests on more LEDs than the others'";
    } else if (last_pose_) {
      const Pose own = poseInCommon(rig_.cameras[*best].mount, results[*best].measurement->pose);
      const double distance_m = (own.position_m - last_pose_->position_m).norm();
      const double allowed_m = settings_.threeLedAllowedJump_m(last_pose_->range_m(), time_s - last_pose_time_s_);
      if (distance_m > allowed_m)
        refusal = "camera '" + rig_.cameras[*best].name + "''s own pose is " + formatNumber(distance_m, 2) +
                  " m from the rig's last (at most " + formatNumber(allowed_m, 2) + " m)";
    }
    if (!refusal.empty()) {
      if (!solution) {
        solution = PoseSolution{};
        solution->solver_id = solver_id_;
      }
      solution->valid = false;
      solution->message = "the cameras disagree (" + disagreement + ") and " + refusal;
      fused.events.push_back("rig: " + solution->message);
    } else {
      MultiCameraSolverInput alone = input;
      for (std::size_t c = 0; c < alone.cameras.size(); ++c)
        if (c != *best) alone.cameras[c].correspondences.clear();
      alone.prior = poseInCommon(rig_.cameras[*best].mount, results[*best].measurement->pose);
      for (std::size_t c = 0; c < identities_by_camera.size(); ++c)
        if (c != *best) identities_by_camera[c].clear();
      fused.events.push_back("rig: the cameras disagree (" + disagreement + "); camera '" + rig_.cameras[*best].name +
                             "' alone, whose own pose rests on the most LEDs (" + std::to_string(best_leds) + ")");
      solution = solve(alone, fused);
    }
  }
  for (auto& identities : identities_by_camera)
    fused.identities.insert(fused.identities.end(), identities.begin(), identities.end());

  if (solution) {
    fused.measurement = std::move(solution);
    PoseSolution& pose = *fused.measurement;
    flagAmbiguousIdentities(pose, fused.identities);
    const std::size_t used = fused.identities.size();
    if (pose.valid && !pose.homing_only && used == 3 && anchor_) {
      const double age_s = time_s - anchor_time_s_;
      const double jump_m = (pose.pose.position_m - anchor_->position_m).norm();
      const double allowed_m = settings_.threeLedAllowedJump_m(anchor_->range_m(), age_s);
      if (jump_m > allowed_m)
        invalidate(fused, "three-sighting pose " + formatNumber(jump_m, 2) + " m from the rig's last pose of four or more (" +
                              formatNumber(age_s, 2) + " s before; at most " + formatNumber(allowed_m, 2) +
                              " m): a wrong root or identity, not used");
    }
    if (pose.valid) pose.pixel_noise_factor = noiseFactorOf(results);
    if (pose.valid && !pose.homing_only) {
      last_pose_ = pose.pose;
      last_pose_time_s_ = time_s;
      if (!pose.ambiguous) prior_ = pose.pose;
      if (!pose.ambiguous && used >= 4) {
        anchor_ = pose.pose;
        anchor_time_s_ = time_s;
      }
    }
  }

  // As for one camera: the filter runs from the first Tracking frame on, coasts through Lost
  // and forgets when every camera is back to Initializing.
  const bool searching = fused.state == TrackerState::Initializing || fused.single_frame;
  if (searching && filtering_) filter_->reset();
  filtering_ = filter_ && !searching && (filtering_ || fused.state == TrackerState::Tracking);
  if (filtering_) {
    const auto started = std::chrono::steady_clock::now();
    fused.estimate = filter_->update(fused.timestamp_ns, fused.measurement);
    fused.timings.push_back(
        {"rig.filter", std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count()});
  }
  return fused;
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
