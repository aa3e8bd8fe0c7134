#pragma once
// The geometry identifier's rule: which detection is which LED, by pose hypotheses checked
// against the whole layout.
//
// Hypotheses: every group of three candidate detections (at most `max_candidates`, best
// first) assigned to every ordered group of three model LEDs gives up to four P3P poses. A pose
// outside the attitude window (roll and pitch near level, yaw within a window of nose-on) is
// dropped. Each remaining pose predicts, for every model LED, a pixel and whether it can be
// seen: in front of the camera, inside the image and not hidden by the hull (a capped
// cylinder; an LED within `visibility_margin_m` of the hull's silhouette may go either way).
// Detections are matched to the LEDs predicted visible; the hypothesis is scored by the
// normalised misfit of the matched LEDs plus a fixed outlier cost for every detection it leaves
// unexplained and every LED it predicts visible that has no detection, plus a soft preference
// for a level attitude and, when given, for the prior pose. The best-scoring hypotheses are
// refined (maximum-likelihood fit of all matched LEDs), matched again with the tight gate, and
// the best after refinement wins. With four or more LEDs the misfit decides; with three, the
// visibility of the unseen LEDs, the attitude window and the prior do.
#include <cstddef>
#include <optional>
#include <vector>

#include "docksight/camera_model.hpp"
#include "docksight/detection.hpp"
#include "docksight/pose.hpp"
#include "docksight/pose_solution.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::plugins::geometry {

// Each member is a parameter of metadata.json (defaults, ranges and help are there).
struct LedAssignmentOptions final {
  double pixel_sigma_px{};        // noise given to every correspondence
  std::size_t max_candidates{};   // detections considered, best first
  // Attitude window: a docking UUV is roughly level and roughly nose-on. The yaw offset is
  // measured from the line of sight (nose pointing at the camera: yaw = 180 deg + bearing).
  double max_roll_deg{};
  double max_pitch_deg{};
  double max_yaw_offset_deg{};
  // A detection is taken for an LED when it lies within the gate of the LED's predicted pixel:
  // gate = max(gate_sigma * pixel_sigma_px, gate_fraction * the layout's image extent), the
  // second term for model errors (calibration, LED positions) that grow with the image size.
  double gate_sigma{};
  double gate_fraction{};
  // The looser gate of a three-LED seed pose, before its refinement with every matched LED.
  double seed_gate_fraction{};
  // LEDs whose line of sight passes within this distance of the hull's surface (or whose pixel
  // lies within `image_margin_px` of the image border) are neither required nor forbidden.
  double visibility_margin_m{};
  double image_margin_px{};
  // Soft preference for a level attitude: roll and pitch cost (angle / sigma)^2.
  double attitude_sigma_deg{};
  // With a prior pose: cost (poseDistance / prior_tolerance)^2, capped at one outlier cost.
  double prior_tolerance{};
  // Hypotheses refined after the seed stage.
  std::size_t refined_hypotheses{};
};

// Error for a model the rule cannot handle (fewer than three LEDs or more than eight, which
// would make the enumeration too slow) or bad options; empty for fewer than three usable
// detections or when no hypothesis fits the attitude window. The correspondences name the
// detections they assign by their exact pixel, in detection order; detections taken for
// no LED (false detections) are left out.
core::Result<std::vector<core::Correspondence>> assignLedsByLayout(
    const std::vector<core::Detection>& detections, const core::UuvModel& uuv, const core::CameraModel& camera,
    const LedAssignmentOptions& options, const std::optional<core::Pose>& prior = std::nullopt);

}  // namespace docksight::plugins::geometry
