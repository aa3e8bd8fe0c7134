#pragma once
// The "geometry" identifier: the layout rule (layout_assignment.hpp) with its options bound to
// the schema of metadata.json, and the homing guess for one or two tracked LEDs.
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
  void reset() override {}  // the rule keeps no history: the prior comes with each frame

  const GeometrySettings& settings() const { return settings_; }

 private:
  GeometrySettings settings_;
};

}  // namespace docksight::plugins::geometry
