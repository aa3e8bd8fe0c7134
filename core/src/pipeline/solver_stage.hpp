#pragma once
// Solve: the pose from the identified detections.
#include <optional>
#include <vector>

#include "docksight/camera_model.hpp"
#include "docksight/frame_result.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/uuv_model.hpp"
#include "docksight/pipeline/pixel_noise_scale.hpp"
#include "stage_log.hpp"

namespace docksight::core {

class SolverStage final {
 public:
  SolverStage(PluginSlot<PoseSolver>& solver, const CameraModel& camera, const UuvModel& uuv)
      : solver_(solver), camera_(camera), uuv_(uuv) {}

  // Empty without a solver or without an identified LED. `prior` is the warm start; none: a
  // cold start. Timed as "solve". With `noise_scale` the pose's residuals join the pooled pixel
  // noise estimate, whose factor the solution carries (the tracking flow); without, the factor
  // is 1 (single frames, trial fits).
  std::optional<PoseSolution> solve(const std::vector<Detection>& detections, const std::vector<LedIdentity>& identities,
                                    const std::optional<Pose>& prior, StageLog& log,
                                    PixelNoiseScale* noise_scale = nullptr);

 private:
  PluginSlot<PoseSolver>& solver_;
  const CameraModel& camera_;
  const UuvModel& uuv_;
};

// A valid pose from identities the identifier could not tell from another assignment (a ring's
// roll, a cross of fins without an attitude window) fits them, and its symmetric twin as well:
// it is flagged ambiguous and says so.
void flagAmbiguousIdentities(PoseSolution& solution, const std::vector<LedIdentity>& identities);

// Each identified detection as the solver sees it: the model LED, the pixel and its noise.
std::vector<Correspondence> correspondencesFor(const std::vector<Detection>& detections,
                                               const std::vector<LedIdentity>& identities);

}  // namespace docksight::core
