#include "geometry_identifier.hpp"

#include <algorithm>
#include <cmath>

#include "plugin_metadata.hpp"

namespace docksight::plugins::geometry {

namespace {

constexpr const char* kLayoutMethod = "layout";
constexpr const char* kHomingGuessMethod = "homing guess";
// A guess, not a fit: the largest blob of a UUV closing nose-on is usually its homing LED.
constexpr double kHomingGuessConfidence = 0.5;

}  // namespace

const core::ParameterBinder<GeometrySettings>& geometryParameterBinder() {
  using S = GeometrySettings;
  using O = LedAssignmentOptions;
  static const core::ParameterBinder<S> binder(
      core::schemaFromMetadataJson(kMetadataJson),
      {{"pixel_sigma_px", {&S::assignment, &O::pixel_sigma_px}},
       {"max_candidates", {&S::assignment, &O::max_candidates}},
       {"max_roll_deg", {&S::assignment, &O::max_roll_deg}},
       {"max_pitch_deg", {&S::assignment, &O::max_pitch_deg}},
       {"max_yaw_offset_deg", {&S::assignment, &O::max_yaw_offset_deg}},
       {"gate_sigma", {&S::assignment, &O::gate_sigma}},
       {"gate_fraction", {&S::assignment, &O::gate_fraction}},
       {"seed_gate_fraction", {&S::assignment, &O::seed_gate_fraction}},
       {"visibility_margin_m", {&S::assignment, &O::visibility_margin_m}},
       {"image_margin_px", {&S::assignment, &O::image_margin_px}},
       {"attitude_sigma_deg", {&S::assignment, &O::attitude_sigma_deg}},
       {"prior_tolerance", {&S::assignment, &O::prior_tolerance}},
       {"refined_hypotheses", {&S::assignment, &O::refined_hypotheses}},
       {"symmetry_tolerance_m", {&S::assignment, &O::symmetry_tolerance_m}},
       {"ambiguity_chi_square", {&S::assignment, &O::ambiguity_chi_square}},
       {"rival_chi_square", {&S::assignment, &O::rival_chi_square}},
       {"guess_homing_led", &S::guess_homing_led}});
  return binder;
}

GeometryIdentifier::GeometryIdentifier() : settings_(geometryParameterBinder().defaults()) {}

core::Status GeometryIdentifier::setParameters(const core::ParameterSet& parameters) {
  auto next = geometryParameterBinder().apply(parameters, settings_);
  if (!next) return core::Status::error(std::string(kPluginId) + ": " + next.error());
  if (next->assignment.seed_gate_fraction < next->assignment.gate_fraction)
    return core::Status::error(std::string(kPluginId) + ": seed_gate_fraction must be at least gate_fraction");
  settings_ = std::move(next).value();
  return core::Status::ok();
}

core::Result<std::vector<core::LedIdentity>> GeometryIdentifier::identify(const core::IdentifierInput& input) {
  if (!input.detections || !input.uuv || !input.camera)
    return core::Status::error(std::string(kPluginId) + ": no detections or models given");
  std::vector<core::LedIdentity> identities;
  if (input.candidates.empty()) return identities;
  std::vector<core::Detection> chosen;
  chosen.reserve(input.candidates.size());
  for (std::size_t index : input.candidates) {
    if (index >= input.detections->size()) return core::Status::error(std::string(kPluginId) + ": candidate out of range");
    chosen.push_back((*input.detections)[index]);
  }
  if (!layout_ || !layout_->describes(*input.uuv, settings_.assignment.symmetry_tolerance_m)) {
    auto layout = analyseLayout(*input.uuv, settings_.assignment.symmetry_tolerance_m, kMaxLayoutLeds);
    if (!layout) return core::Status::error(std::string(kPluginId) + ": " + layout.error());
    layout_ = std::move(layout).value();
    inherited_ambiguity_ = false;
  }
  // The frame's other detections: an LED seen there but not (yet) a candidate is not missing.
  seen_px_.clear();
  for (std::size_t i = 0; i < input.detections->size(); ++i) {
    if (std::find(input.candidates.begin(), input.candidates.end(), i) != input.candidates.end()) continue;
    const cv::Point2d& centroid = (*input.detections)[i].centroid_px;
    if (std::isfinite(centroid.x) && std::isfinite(centroid.y)) seen_px_.emplace_back(centroid.x, centroid.y);
  }
  auto assigned = identifyByLayout(chosen, *input.uuv, *layout_, *input.camera, settings_.assignment,
                                   input.prior_pose, seen_px_);
  if (!assigned) return core::Status::error(std::string(kPluginId) + ": " + assigned.error());
  const bool ambiguous =
      assigned->ambiguous || (assigned->ambiguous_without_prior && input.sequence && inherited_ambiguity_);
  if (!assigned->correspondences.empty() && input.sequence) inherited_ambiguity_ = ambiguous;
  for (const auto& c : assigned->correspondences) {
    for (std::size_t i = 0; i < chosen.size(); ++i) {
      if (chosen[i].centroid_px.x == c.pixel.x() && chosen[i].centroid_px.y == c.pixel.y()) {
        identities.push_back({input.candidates[i], c.led_index, 1.0, kLayoutMethod, ambiguous});
        break;
      }
    }
  }
  // With one or two candidates no layout can be fitted; while tracking a closing UUV, the
  // largest blob is taken for its homing LED. A lone blob in a frame on its own may be anything.
  if (identities.empty() && settings_.guess_homing_led && input.sequence && chosen.size() < 3) {
    std::size_t largest = 0;
    for (std::size_t i = 1; i < chosen.size(); ++i)
      if (chosen[i].area_px > chosen[largest].area_px) largest = i;
    identities.push_back(
        {input.candidates[largest], input.uuv->homingLedIndex(), kHomingGuessConfidence, kHomingGuessMethod, false});
  }
  return identities;
}

}  // namespace docksight::plugins::geometry
