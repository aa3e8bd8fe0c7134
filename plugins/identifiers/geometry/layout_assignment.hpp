#pragma once
// The geometry identifier's rule: which detection is which LED, by pose hypotheses checked
// against the whole layout.
//
// Hypotheses: groups of three candidate detections (at most `max_candidates`, best first, and
// at most three per LED) assigned to ordered groups of three model LEDs (one per symmetry
// class, layout_analysis.hpp) give up to four P3P poses each, and each pose's symmetric
// images. A pose outside the attitude window (when limits are set) is dropped. A cheap
// screen first counts, in normalised coordinates, how many other LEDs land near a detection;
// a pose that cannot explain enough detections is dropped before the full test. That test
// predicts, for every model LED, a pixel and whether it can be seen: in front of the camera,
// inside the image and not hidden by the hull (a capped cylinder; an LED within
// `visibility_margin_m` of the hull's silhouette may go either way). Detections are matched
// to the LEDs predicted visible; the hypothesis is scored by the normalised misfit of the
// matched LEDs plus a fixed outlier cost for every detection it leaves unexplained and every
// LED it predicts visible that has no detection, plus a soft preference for a level attitude
// and, when given, for the prior pose. The best-scoring hypotheses are refined
// (maximum-likelihood fit of all matched LEDs) and matched again with the tight gate.
//
// Order of the search: the prior first (while tracking, the previous or predicted pose
// usually explains every LED at once); then the detection triples, best first, looking for
// poses that explain four or more LEDs; only when none does, poses of three. It stops at the
// first refined hypothesis that matches four or more LEDs and misses none it predicts
// visible: another assignment could then only fit by a coincidence of four points, or by a
// symmetry of the layout, which the last step tries. With three LEDs the visibility of the
// unseen LEDs, the attitude window and the prior decide.
#include <cstddef>
#include <optional>
#include <vector>

#include "docksight/camera_model.hpp"
#include "docksight/detection.hpp"
#include "docksight/pose.hpp"
#include "docksight/pose_solution.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"
#include "layout_analysis.hpp"

namespace docksight::plugins::geometry {

// The largest layout and candidate count the rule takes.
inline constexpr std::size_t kMaxLayoutLeds = 32;
inline constexpr std::size_t kMaxCandidatesPerLed = 3;

// Each member is a parameter of metadata.json (defaults, ranges and help are there).
struct LedAssignmentOptions final {
  double pixel_sigma_px{};        // noise given to every correspondence
  std::size_t max_candidates{};   // detections considered, best first (and at most 3 per LED)
  // Attitude window, for vehicles known to stay roughly level and nose-on (180 deg each: no
  // limit). The yaw offset is measured from the line of sight (nose pointing at the camera:
  // yaw = 180 deg + bearing). The model's own window (UuvModel::attitude) tightens it: a
  // vehicle's model says it stays level, a docking ring's says nothing.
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
  // Soft preference for a level attitude: roll and pitch cost (angle / sigma)^2 (0: none; the
  // model's level_sigma_deg, when set, is the preference if this is 0 and caps it if not).
  double attitude_sigma_deg{};
  // With a prior pose: cost (poseDistance / prior_tolerance)^2, capped at one outlier cost.
  double prior_tolerance{};
  // Hypotheses refined after the seed stage.
  std::size_t refined_hypotheses{};
  // LED positions this close to a symmetric image count as symmetric.
  double symmetry_tolerance_m{};
  // A symmetric alternative whose cost is within this of the best one's fits as well.
  double ambiguity_chi_square{};
  // The same for any other assignment of four or more LEDs (0: never). Off by default: in the
  // closed-loop approach such near rivals (a stray light where a tilted vehicle's nose would be)
  // are rare and the best fit was right, while flagging them delayed the first pose.
  double rival_chi_square{};
};

struct LayoutAssignment final {
  // The detections assigned, named by their exact pixel, in detection order; detections taken
  // for no LED (false detections) are left out.
  std::vector<core::Correspondence> correspondences;
  std::optional<core::Pose> pose;  // the hypothesis' refined pose
  // A symmetric image of the assignment fits as well, all costs counted.
  bool ambiguous = false;
  // The same with the prior's cost left out: true while only the prior tells the two apart.
  bool ambiguous_without_prior = false;
};

// Error for a layout the rule cannot handle (fewer than three LEDs or more than 32, or all on
// one line), an analysis of another layout, or bad options; no correspondences for fewer than
// three usable detections or when no hypothesis explains most of the candidates.
//
// `seen_px` are the frame's other detections, those not offered as candidates (while tracking,
// blobs whose tracks are not confirmed yet): an LED a hypothesis predicts visible where one of
// them lies was seen, so it does not count against the hypothesis as missed. Without them a
// vehicle whose fourth LED has just come into view would be explained more cheaply by a wrong
// three-LED pose that predicts that LED hidden.
core::Result<LayoutAssignment> identifyByLayout(const std::vector<core::Detection>& detections,
                                                const core::UuvModel& uuv, const LayoutAnalysis& layout,
                                                const core::CameraModel& camera, const LedAssignmentOptions& options,
                                                const std::optional<core::Pose>& prior = std::nullopt,
                                                const std::vector<Eigen::Vector2d>& seen_px = {});

// The correspondences of identifyByLayout, analysing the layout on each call (the identifier
// keeps its analysis between frames).
core::Result<std::vector<core::Correspondence>> assignLedsByLayout(
    const std::vector<core::Detection>& detections, const core::UuvModel& uuv, const core::CameraModel& camera,
    const LedAssignmentOptions& options, const std::optional<core::Pose>& prior = std::nullopt);

}  // namespace docksight::plugins::geometry
