#include "flashing_identifier.hpp"

#include <algorithm>

#include "plugin_metadata.hpp"

namespace docksight::plugins::flashing {

namespace {

constexpr const char* kFlashMethod = "flash code";

struct Decoded final {
  std::size_t detection_index = 0;
  core::CodeMatch match;
};

}  // namespace

const core::ParameterBinder<FlashDecoderSettings>& flashingParameterBinder() {
  using S = FlashDecoderSettings;
  static const core::ParameterBinder<S> binder(core::schemaFromMetadataJson(kMetadataJson),
                                               {{"window_frames", &S::window_frames},
                                                {"max_bit_errors", &S::max_bit_errors},
                                                {"min_margin_bits", &S::min_margin_bits},
                                                {"min_contrast", &S::min_contrast},
                                                {"max_gap_frames", &S::max_gap_frames}});
  return binder;
}

FlashingIdentifier::FlashingIdentifier() : settings_(flashingParameterBinder().defaults()) {}

core::Status FlashingIdentifier::setParameters(const core::ParameterSet& parameters) {
  auto next = flashingParameterBinder().apply(parameters, settings_);
  if (!next) return core::Status::error(std::string(kPluginId) + ": " + next.error());
  settings_ = std::move(next).value();
  if (!codes_.empty()) {
    if (core::Status s = decoder_.configure(codes_, settings_); !s.isOk())
      return core::Status::error(std::string(kPluginId) + ": " + s.message());
  }
  return core::Status::ok();
}

core::Status FlashingIdentifier::configureFor(const core::UuvModel& uuv) {
  bool same = codes_.size() == uuv.leds.size();
  for (std::size_t i = 0; same && i < uuv.leds.size(); ++i) same = codes_[i] == uuv.leds[i].flash_code;
  if (same && decoder_.window() > 0) return core::Status::ok();
  std::vector<std::string> codes;
  codes.reserve(uuv.leds.size());
  for (const core::Led& led : uuv.leds) {
    if (led.flash_code.empty())
      return core::Status::error("LED '" + led.id + "' has no flash code (uuv.json 'flash_code'); 'docksight-cli codes' designs a set");
    codes.push_back(led.flash_code);
  }
  if (core::Status s = decoder_.configure(codes, settings_); !s.isOk()) return s;
  codes_ = std::move(codes);
  return core::Status::ok();
}

core::Result<std::vector<core::LedIdentity>> FlashingIdentifier::identify(const core::IdentifierInput& input) {
  if (!input.detections || !input.uuv || !input.frame)
    return core::Status::error(std::string(kPluginId) + ": no frame, detections or model given");
  if (core::Status s = configureFor(*input.uuv); !s.isOk())
    return core::Status::error(std::string(kPluginId) + ": " + s.message());
  std::vector<core::LedIdentity> identities;
  // A code shows over frames: a frame on its own, or a trial fit, names nothing and leaves the
  // histories as they are.
  if (!input.sequence || !input.followed_tracks) return identities;
  decoder_.observe(input.frame->timestamp_s(), input.frame->exposure_us, *input.followed_tracks, *input.detections);

  // The candidates, and while the tracker tracks the LEDs also every other blob it follows
  // whose window shows a code: a code held over a whole window vouches for a blob as the
  // tracker's persistence does (a fish or a lamp shows none), and an LED whose dim frames fall
  // below detection at range stays tentative for the tracker long after its code is read.
  std::vector<Decoded> decoded;
  for (std::size_t candidate : input.candidates)
    if (candidate >= input.detections->size())
      return core::Status::error(std::string(kPluginId) + ": candidate out of range");
  const bool tracking = input.tracks && !input.tracks->empty();
  for (const core::Track& track : *input.followed_tracks) {
    if (track.detection_index < 0 || static_cast<std::size_t>(track.detection_index) >= input.detections->size())
      continue;
    const auto index = static_cast<std::size_t>(track.detection_index);
    const bool candidate = std::find(input.candidates.begin(), input.candidates.end(), index) != input.candidates.end();
    if (!candidate && !tracking) continue;
    const auto match = decoder_.decode(track.id);
    if (!match || match->ambiguous) continue;
    decoded.push_back({index, *match});
  }
  const double window = static_cast<double>(std::max<std::size_t>(decoder_.window(), 1));
  for (std::size_t i = 0; i < decoded.size(); ++i) {
    bool keeps = true;
    for (std::size_t j = 0; j < decoded.size() && keeps; ++j) {
      if (j == i || decoded[j].match.led != decoded[i].match.led) continue;
      keeps = decoded[i].match.distance < decoded[j].match.distance;
    }
    if (!keeps) continue;
    const double confidence = 1.0 - static_cast<double>(decoded[i].match.distance) / window;
    identities.push_back({decoded[i].detection_index, decoded[i].match.led, confidence, kFlashMethod, false});
  }
  return identities;
}

}  // namespace docksight::plugins::flashing
