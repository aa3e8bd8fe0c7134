#pragma once
// The "colour" identifier: the colour classifier (colour_classifier.hpp) with its options bound
// to the schema of metadata.json. A candidate whose measured colour (IdentifierInput::colours)
// is given one of the model's colours names the LED of that colour when the model has only one;
// LEDs that share a colour are left to another identifier. Two blobs given one LED: the nearer
// keeps it, a tie names neither. On mono frames nothing is named.
#include <vector>

#include "colour_classifier.hpp"
#include "docksight/interfaces/led_identifier.hpp"
#include "docksight/parameter_binding.hpp"

namespace docksight::plugins::colour {

const core::ParameterBinder<ColourSettings>& colourParameterBinder();

class ColourIdentifier final : public core::LedIdentifier {
 public:
  ColourIdentifier();

  core::Status setParameters(const core::ParameterSet& parameters) override;
  core::Result<std::vector<core::LedIdentity>> identify(const core::IdentifierInput& input) override;
  void reset() override { classifier_.reset(); }

  const ColourClassifier& classifier() const { return classifier_; }

 private:
  void configureFor(const core::UuvModel& uuv);

  ColourSettings settings_;
  ColourClassifier classifier_;
  std::vector<core::LedColour> model_colours_;  // per LED, as configured
};

}  // namespace docksight::plugins::colour
