#pragma once
// One pose per instant from a camera rig (ALGORITHMS section 8, report Annex B). Each camera
// runs its own pipeline (detection, tracking, identification, its own single-camera pose);
// RigFusion takes their results of one instant, hands every camera's identified LEDs together
// to a multi-camera solver and gives one FrameResult in the rig's common frame. A camera that
// sees nothing (covered, or the UUV out of its view) adds no sighting and the others carry the
// pose; two LEDs in one camera and a third in another are already enough.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "docksight/frame_result.hpp"
#include "docksight/ground_truth.hpp"
#include "docksight/interfaces/pose_filter.hpp"
#include "docksight/interfaces/pose_solver.hpp"
#include "docksight/pipeline/pipeline_settings.hpp"
#include "docksight/pose/camera_rig.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

// The cameras' frames of one instant: the same frame number, stamps at most this far apart.
inline constexpr std::int64_t kRigSameInstant_ns = 1'000'000;

class RigFusion final {
 public:
  // `solver` must take a rig (PoseSolver::solvesMultiCamera); `filter` (optional) smooths the
  // rig's pose; both configured by the caller. `settings`: the pipeline owner's parameters, whose
  // three-LED allowance and rig_max_misfit_increase_px the checks below use.
  static Result<std::unique_ptr<RigFusion>> create(CameraRig rig, UuvModel uuv, std::unique_ptr<PoseSolver> solver,
                                                   std::string solver_id, std::unique_ptr<PoseFilter> filter = nullptr,
                                                   PipelineSettings settings = pipelineParameterBinder().defaults());

  // `results`: one per rig camera, in the rig's order, all of one instant (else an error
  // naming the camera that differs). The fused result carries:
  //  - the first camera's frame, frame number, stamp, exposure and gain;
  //  - every camera's detections and tracks, one after another in rig order, and the
  //    identities (sightings) the rig's pose used, re-pointed at them, so that an LED seen by
  //    two cameras appears twice; candidates and regions of interest are left out;
  //  - the most advanced tracker state of any camera (Tracking, else Acquiring, Lost,
  //    Initializing), or single_frame when every camera solved single frames;
  //  - every camera's events and stage timings, prefixed with the camera's name, then the
  //    rig's own events ("rig: ...") and the rig solve's time as "rig.solve";
  //  - the multi-camera solver's pose in the common frame, warm-started from the last frame's
  //    valid pose; none when no camera identified an LED. It is ambiguous when any identity
  //    used is. Its pixel noise factor is the cameras' own (PoseSolution::pixel_noise_factor
  //    of their valid poses) averaged over their sightings, 1 when none has one.
  // The checks, each with its reason in the events and the pose's message:
  //  - a camera that identified three or more LEDs and whose own pose refused them (a wrong
  //    root or identity, a misfit) adds none of them;
  //  - cameras that disagree (rig_max_misfit_increase_px) leave the pose to the
  //    one camera whose own pose rests on the most LEDs, solved alone, when no other has as
  //    many and it is near the rig's last valid pose (the three-sighting allowance); otherwise
  //    the pose is invalid;
  //  - a pose from three sightings (several exact solutions; a wrong identity fits exactly) far
  //    from the last one of four or more (the three-LED allowance) is invalid.
  // With a filter, its estimate on every frame from the first Tracking one on (with the pose or
  // without: it coasts through Lost), timed as "rig.filter"; the filter is reset when every
  // camera is back in Initializing, as one camera's pipeline does.
  Result<FrameResult> fuse(const std::vector<FrameResult>& results);
  // Forgets the warm start, the last poses and the filter's history.
  void reset();

  const CameraRig& rig() const { return rig_; }
  const UuvModel& uuv() const { return uuv_; }

 private:
  RigFusion(CameraRig rig, UuvModel uuv, std::unique_ptr<PoseSolver> solver, std::string solver_id,
            std::unique_ptr<PoseFilter> filter, PipelineSettings settings);
  // One solve of `input`; its failure is an event of `fused`.
  std::optional<PoseSolution> solve(const MultiCameraSolverInput& input, FrameResult& fused);
  // The camera whose LEDs fit the joint pose much worse than its own pose fits them, if any.
  std::optional<std::size_t> disagreeingCamera(const MultiCameraSolverInput& input,
                                               const std::vector<FrameResult>& results, const Pose& joint) const;

  CameraRig rig_;
  UuvModel uuv_;
  std::unique_ptr<PoseSolver> solver_;
  std::string solver_id_;
  std::unique_ptr<PoseFilter> filter_;
  PipelineSettings settings_;
  bool filtering_ = false;  // the filter has run since the rig last reached Tracking
  std::optional<Pose> prior_;  // the last frame's valid, unambiguous pose (common frame)
  std::optional<Pose> last_pose_;  // the last valid pose, and when
  double last_pose_time_s_ = 0.0;
  std::optional<Pose> anchor_;  // the last valid, unambiguous pose of four or more sightings, and when
  double anchor_time_s_ = 0.0;
};

// The common-frame truth of one instant from the cameras' truths (rig order; null where a
// camera has none): the pose through the first camera with truth's mount; an LED visible when
// any camera sees it, at the pixel of the first camera that does (else the first camera's
// projection). Empty when no camera has truth.
std::optional<GroundTruth> rigTruth(const CameraRig& rig, const std::vector<const GroundTruth*>& truths);

}  // namespace docksight::core
