#pragma once
// The "geometry" identifier: the layout rule (layout_assignment.hpp) with its options bound to
// the schema of metadata.json, and the homing guess for one or two tracked LEDs. It keeps the
// layout's analysis between frames, and whether the lock it holds began ambiguous: a prior
// carried from an ambiguous frame tells symmetric assignments apart only by repeating the
// first frame's guess, so the ambiguity stays until the sequence is reset.
#include <optional>
#include <vector>

#include "docksight/interfaces/led_identifier.hpp"
#include "docksight/parameter_binding.hpp"
#include "layout_assignment.hpp"

namespace docksight::plugins::geometry {

struct GeometrySettings final {
  LedAssignmentOptions assignment;
  bool guess_homing_led{};
};

const core::ParameterBinder<GeometrySettings>& geometryParameterBinder();

class GeometryIdentifier final : public core::LedIdentifier {
 public:
  GeometryIdentifier();

  core::Status setParameters(const core::ParameterSet& parameters) override;
  core::Result<std::vector<core::LedIdentity>> identify(const core::IdentifierInput& input) override;
  void reset() override { inherited_ambiguity_ = false; }

  const GeometrySettings& settings() const { return settings_; }

 private:
  GeometrySettings settings_;
  std::optional<LayoutAnalysis> layout_;
  bool inherited_ambiguity_ = false;
  std::vector<Eigen::Vector2d> seen_px_;  // the frame's detections that are not candidates
};

}  // namespace docksight::plugins::geometry
