#include "colour_identifier.hpp"

#include <algorithm>
#include <optional>

#include "plugin_metadata.hpp"

namespace docksight::plugins::colour {

namespace {

constexpr const char* kColourMethod = "colour";

struct Proposal final {
  std::size_t detection_index = 0;
  std::size_t led_index = 0;
  ColourMatch match;
};

}  // namespace

const core::ParameterBinder<ColourSettings>& colourParameterBinder() {
  using S = ColourSettings;
  static const core::ParameterBinder<S> binder(core::schemaFromMetadataJson(kMetadataJson),
                                               {{"water_b", &S::water_b},
                                                {"water_g", &S::water_g},
                                                {"water_r", &S::water_r},
                                                {"learn_water", &S::learn_water},
                                                {"learning_rate", &S::learning_rate},
                                                {"max_distance", &S::max_distance},
                                                {"min_margin", &S::min_margin},
                                                {"min_separation", &S::min_separation},
                                                {"channel_floor", &S::channel_floor}});
  return binder;
}

ColourIdentifier::ColourIdentifier() : settings_(colourParameterBinder().defaults()) {
  classifier_.configure(settings_);
}

core::Status ColourIdentifier::setParameters(const core::ParameterSet& parameters) {
  auto next = colourParameterBinder().apply(parameters, settings_);
  if (!next) return core::Status::error(std::string(kPluginId) + ": " + next.error());
  settings_ = std::move(next).value();
  classifier_.configure(settings_);
  return core::Status::ok();
}

void ColourIdentifier::configureFor(const core::UuvModel& uuv) {
  std::vector<core::LedColour> colours;
  colours.reserve(uuv.leds.size());
  for (const core::Led& led : uuv.leds) colours.push_back(led.colour);
  if (colours == model_colours_) return;
  model_colours_ = colours;
  classifier_.setPalette(colours);
}

core::Result<std::vector<core::LedIdentity>> ColourIdentifier::identify(const core::IdentifierInput& input) {
  if (!input.detections || !input.uuv)
    return core::Status::error(std::string(kPluginId) + ": no detections or model given");
  configureFor(*input.uuv);
  std::vector<core::LedIdentity> identities;
  if (input.colours.empty()) return identities;  // a mono frame
  // The water's tint from this frame's blobs together: followed over a sequence, used for this
  // frame alone by a trial fit or a frame on its own.
  std::vector<Eigen::Vector2d> observed;
  for (std::size_t candidate : input.candidates) {
    if (candidate >= input.detections->size())
      return core::Status::error(std::string(kPluginId) + ": candidate out of range");
    if (candidate < input.colours.size() && input.colours[candidate])
      if (const auto chroma = logChromaticity(input.colours[candidate]->mean_bgr)) observed.push_back(*chroma);
  }
  // A trial fit or a frame on its own works on a copy, so that the followed tint is untouched.
  std::optional<ColourClassifier> trial;
  if (!input.sequence) trial = classifier_;
  ColourClassifier& classifier = trial ? *trial : classifier_;
  if (settings_.learn_water) {
    bool ambiguous = false;
    const auto fitted = classifier.fitTint(observed, &ambiguous);
    if (fitted) {
      if (input.sequence) classifier.follow(*fitted);
      else classifier.setTint(*fitted);
    }
    // Until a frame has shown the tint, colours are not trusted (the water of a far approach
    // makes a white LED look green or blue), nor in a frame that two tints explain as well.
    if (ambiguous || (!fitted && !classifier.hasFollowed())) return identities;
  }
  std::vector<Proposal> proposals;
  for (std::size_t candidate : input.candidates) {
    if (candidate >= input.colours.size() || !input.colours[candidate]) continue;
    const auto match = classifier.classify(input.colours[candidate]->mean_bgr);
    if (!match) continue;
    // The model's only LED of that colour, if it has one.
    std::optional<std::size_t> led;
    std::size_t carriers = 0;
    for (std::size_t i = 0; i < model_colours_.size(); ++i) {
      if (model_colours_[i] != match->colour) continue;
      ++carriers;
      led = i;
    }
    if (carriers != 1) continue;
    proposals.push_back({candidate, *led, *match});
  }
  for (std::size_t i = 0; i < proposals.size(); ++i) {
    bool keeps = true;
    for (std::size_t j = 0; j < proposals.size() && keeps; ++j)
      if (j != i && proposals[j].led_index == proposals[i].led_index)
        keeps = proposals[i].match.distance < proposals[j].match.distance;
    if (!keeps) continue;
    const Proposal& p = proposals[i];
    const double confidence = std::clamp(1.0 - p.match.distance / settings_.max_distance, 0.0, 1.0);
    identities.push_back({p.detection_index, p.led_index, confidence, kColourMethod, false});
  }
  return identities;
}

}  // namespace docksight::plugins::colour
