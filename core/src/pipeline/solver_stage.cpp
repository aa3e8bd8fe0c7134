#include "solver_stage.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "docksight/pose/model_uncertainty.hpp"

namespace docksight::core {

std::vector<Correspondence> correspondencesFor(const std::vector<Detection>& detections,
                                               const std::vector<LedIdentity>& identities) {
  std::vector<Correspondence> correspondences;
  correspondences.reserve(identities.size());
  for (const auto& identity : identities) {
    const Detection& detection = detections[identity.detection_index];
    Correspondence c;
    c.led_index = identity.led_index;
    c.pixel = {detection.centroid_px.x, detection.centroid_px.y};
    // A blob's centroid is better than its size suggests, but never better than a tenth of a
    // pixel; a bigger or dimmer blob is noisier.
    c.sigma_px = std::clamp(0.25 * std::sqrt(std::max(detection.area_px, 1.0) / std::numbers::pi), 0.1, 5.0);
    correspondences.push_back(c);
  }
  return correspondences;
}

void flagAmbiguousIdentities(PoseSolution& solution, const std::vector<LedIdentity>& identities) {
  if (!solution.valid || solution.ambiguous ||
      std::none_of(identities.begin(), identities.end(), [](const LedIdentity& identity) { return identity.ambiguous; }))
    return;
  solution.ambiguous = true;
  if (solution.message.empty()) solution.message = "ambiguous identification: a symmetric assignment of the LEDs fits as well";
}

std::optional<PoseSolution> SolverStage::solve(const std::vector<Detection>& detections,
                                               const std::vector<LedIdentity>& identities,
                                               const std::optional<Pose>& prior, StageLog& log,
                                               PixelNoiseScale* noise_scale) {
  if (!solver_ || identities.empty()) return std::nullopt;
  auto timer = log.time("solve");
  SolverInput input;
  input.camera = &camera_;
  input.uuv = &uuv_;
  input.correspondences = correspondencesFor(detections, identities);
  input.prior = prior;
  auto solved = solver_.instance->solve(input);
  if (!solved) {
    log.event("solver " + solver_.id + ": " + solved.error());
    return std::nullopt;
  }
  PoseSolution solution = std::move(solved).value();
  flagAmbiguousIdentities(solution, identities);
  if (noise_scale && solution.valid && !solution.homing_only && solution.covariance) {
    // Only a pose with spare equations says how good its centroids were; an ambiguous one may
    // be the wrong root, whose residuals say nothing about the noise.
    const std::size_t n = input.correspondences.size();
    if (n >= 4 && !solution.ambiguous) {
      if (const auto squares = normalisedResidualSquares(camera_, uuv_, input.correspondences, solution.pose))
        noise_scale->add(*squares, 2 * n - 6);
    }
    solution.pixel_noise_factor = noise_scale->varianceFactor();
  }
  // A calibration that states its own uncertainty widens every pose's covariance by what that
  // uncertainty moves the pose (the solver saw only the pixel noise).
  if (solution.valid && !solution.homing_only && solution.covariance && hasModelUncertainty(camera_, uuv_)) {
    auto model = modelPoseCovariance(camera_, uuv_, input.correspondences, solution.pose);
    if (model) *solution.covariance += model.value();
    else log.event("solver " + solver_.id + ": " + model.error());
  }
  return solution;
}

}  // namespace docksight::core
