#include "docksight/pose/multi_camera_pose.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "docksight/pose/camera_rig.hpp"
#include "docksight/pose/multi_camera_lsq.hpp"
#include "docksight/pose/p3p.hpp"
#include "docksight/pose/pose_observations.hpp"
#include "docksight/pose/rig_view.hpp"
#include "docksight/pose/solution_checks.hpp"
#include "docksight/pose/watt_lsq_pose.hpp"
#include "docksight/units.hpp"

namespace docksight::core {

namespace {

Eigen::Vector3d anglesOf(const Pose& pose) { return {pose.roll_rad, pose.pitch_rad, pose.yaw_rad}; }

PoseSolution invalid(const std::string& solver_id, const std::string& why, int n_leds) {
  PoseSolution solution;
  solution.solver_id = solver_id;
  solution.valid = false;
  solution.message = why;
  solution.n_leds = n_leds;
  return solution;
}

bool fits(const WattLsqResult& run, std::span<const RigView> views, double max_rms_px) {
  if (!run.converged || !run.pose.isFinite()) return false;
  const auto misfit = rigParaxialRms_px(views, run.pose);
  return misfit && *misfit <= max_rms_px;
}

// The distinct LEDs seen by any camera must span a plane: otherwise the rotation about their
// line is not observable however many cameras see them.
Status checkRigGeometry(const std::vector<PoseObservations>& per_camera, std::size_t led_count) {
  std::vector<bool> seen(led_count, false);
  PoseObservations distinct;
  for (const PoseObservations& obs : per_camera) {
    for (std::size_t i = 0; i < obs.size(); ++i) {
      if (seen[obs.led_index[i]]) continue;
      seen[obs.led_index[i]] = true;
      distinct.led_index.push_back(obs.led_index[i]);
      distinct.body_m.push_back(obs.body_m[i]);
    }
  }
  if (distinct.size() < 3)
    return Status::error("multi-camera: only " + std::to_string(distinct.size()) +
                         " different LEDs are seen; at least 3 are needed whatever the number of cameras");
  return checkPoseGeometry(distinct);
}

// Starting attitudes when no camera sees three LEDs: every 45 deg of yaw at level, nose up and
// nose down. Annex A's iteration converges from far, so a coarse set finds every minimum.
std::vector<Pose> attitudeGrid() {
  std::vector<Pose> starts;
  for (int pitch = -1; pitch <= 1; ++pitch) {
    for (int yaw = 0; yaw < 8; ++yaw) {
      Pose p;
      p.pitch_rad = degToRad(30.0 * pitch);
      p.yaw_rad = wrapAngle(degToRad(45.0 * yaw));
      starts.push_back(p);
    }
  }
  return starts;
}

}  // namespace

Result<PoseSolution> solveMultiCameraPose(const MultiCameraSolverInput& input, const MultiCameraPoseOptions& options) {
  const std::string& id = options.solver_id;
  if (input.uuv == nullptr) return Status::error(id + ": no UUV model");
  if (input.cameras.empty()) return Status::error(id + ": no camera");
  std::vector<PoseObservations> per_camera;
  per_camera.reserve(input.cameras.size());  // the views point into it
  std::vector<RigView> views;
  views.reserve(input.cameras.size());
  for (std::size_t c = 0; c < input.cameras.size(); ++c) {
    const CameraSightings& sightings = input.cameras[c];
    const std::string which =
        id + ": camera '" + (sightings.camera_name.empty() ? std::to_string(c) : sightings.camera_name) + "'";
    if (!sightings.mount.isFinite()) return Status::error(which + ": the mount pose is not finite");
    SolverInput one;
    one.camera = sightings.camera;
    one.uuv = input.uuv;
    one.correspondences = sightings.correspondences;
    auto prepared = preparePoseObservations(one);
    if (!prepared) return Status::error(which + ": " + prepared.error());
    per_camera.push_back(std::move(prepared.value()));
    RigView view;
    view.camera = sightings.camera;
    view.observations = &per_camera.back();
    view.rotation = sightings.mount.rotation();
    view.position_m = sightings.mount.position_m;
    views.push_back(view);
  }
  const std::size_t n = sightingCount(views);
  const int n_leds = static_cast<int>(n);
  if (n < 3)
    return invalid(id, id + ": " + std::to_string(n) + " LED sightings over all cameras, at least 3 are needed", n_leds);
  if (const Status geometry = checkRigGeometry(per_camera, input.uuv->leds.size()); !geometry)
    return invalid(id, geometry.message(), n_leds);

  MultiCameraLsq lsq(options.lsq);
  if (const Status set = lsq.setObservations(views); !set) return invalid(id, set.message(), n_leds);

  const std::optional<Pose> prior = input.prior && input.prior->isFinite() ? input.prior : std::nullopt;
  std::optional<WattLsqResult> chosen;
  std::vector<WattLsqResult> distinct_runs;  // exactly three sightings: every fitting minimum
  const auto consider = [&](const WattLsqResult& run) {
    if (!fits(run, views, options.max_reprojection_rms_px)) return;
    if (n == 3) {
      for (const WattLsqResult& r : distinct_runs)
        if (poseDistance(run.pose, r.pose) < 1e-6) return;
      distinct_runs.push_back(run);
    } else if (!chosen || run.cost < chosen->cost) {
      chosen = run;
    }
  };

  if (prior && n > 3) {
    WattLsqResult run = lsq.solve(anglesOf(*prior));
    if (fits(run, views, options.max_reprojection_rms_px)) chosen = std::move(run);
  }
  if (!chosen) {
    // Cold start: Newton from each camera's closed-form candidates in order of fit (the first
    // few, as the single-camera solver does), expressed in the common frame.
    constexpr std::size_t kCandidatesPerCamera = 3;
    bool any_camera_has_three = false;
    for (std::size_t c = 0; c < views.size(); ++c) {
      if (per_camera[c].size() < 3) continue;
      any_camera_has_three = true;
      std::vector<Pose> candidates;
      if (per_camera[c].size() == 3) {
        const PoseObservations& o = per_camera[c];
        candidates = enumerateP3P({o.normalised[0], o.normalised[1], o.normalised[2]},
                                  {o.body_m[0], o.body_m[1], o.body_m[2]});
      } else {
        candidates = coldStartCandidates(per_camera[c], *views[c].camera);
        if (candidates.size() > kCandidatesPerCamera) candidates.resize(kCandidatesPerCamera);
      }
      for (const Pose& candidate : candidates)
        consider(lsq.solve(anglesOf(poseInCommon(input.cameras[c].mount, candidate))));
    }
    if (!any_camera_has_three || (!chosen && distinct_runs.empty())) {
      for (const Pose& start : attitudeGrid()) consider(lsq.solve(anglesOf(start)));
    }
  }

  bool ambiguous = false;
  std::string note;
  if (n == 3) {
    if (distinct_runs.empty())
      return invalid(id, id + ": no pose puts the three sightings in front of their cameras", n_leds);
    std::vector<Pose> poses;
    for (const WattLsqResult& r : distinct_runs) poses.push_back(r.pose);
    const CandidateChoice choice = chooseCandidate(poses, prior, options.ambiguity_ratio);
    chosen = distinct_runs[choice.index];
    ambiguous = choice.ambiguous;
    note = choice.note;
  }
  if (!chosen) return invalid(id, id + ": no pose fits the identified LEDs of every camera", n_leds);

  PoseSolution solution;
  solution.solver_id = id;
  solution.pose = chosen->pose;
  solution.iterations = chosen->iterations;
  solution.restricted_step_used = chosen->restricted_step_used;
  solution.final_cost = chosen->cost;
  solution.ambiguous = ambiguous;
  solution.message = note;
  MisfitModel model = MisfitModel::Paraxial;
  if (options.refine) {
    const RefinementResult refined = refineRigPose(views, chosen->pose, options.refinement);
    if (refined.converged && refined.pose.isFinite()) {
      solution.pose = refined.pose;
      solution.covariance = refined.covariance;
      model = MisfitModel::Full;
    } else {
      solution.message += (solution.message.empty() ? "" : "; ") + refined.message + " (Annex B pose kept)";
    }
  }
  acceptRigSolution(solution, views, model, options.max_reprojection_rms_px);
  return solution;
}

}  // namespace docksight::core
