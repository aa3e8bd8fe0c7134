#include "truth_identifier.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "plugin_metadata.hpp"

namespace docksight::plugins::truth {

namespace {

constexpr const char* kTruthMethod = "truth";

struct Pairing final {
  double distance_px = 0.0;
  std::size_t detection_index = 0;
  std::size_t led_index = 0;
};

}  // namespace

const core::ParameterBinder<TruthSettings>& truthParameterBinder() {
  using S = TruthSettings;
  static const core::ParameterBinder<S> binder(
      core::schemaFromMetadataJson(kMetadataJson),
      {{"match_radius_px", &S::match_radius_px}, {"use_all_detections", &S::use_all_detections}});
  return binder;
}

TruthIdentifier::TruthIdentifier() : settings_(truthParameterBinder().defaults()) {}

core::Status TruthIdentifier::setParameters(const core::ParameterSet& parameters) {
  auto next = truthParameterBinder().apply(parameters, settings_);
  if (!next) return core::Status::error(std::string(kPluginId) + ": " + next.error());
  settings_ = std::move(next).value();
  return core::Status::ok();
}

core::Result<std::vector<core::LedIdentity>> TruthIdentifier::identify(const core::IdentifierInput& input) {
  const std::string id(kPluginId);
  if (!input.detections || !input.uuv) return core::Status::error(id + ": no detections or model given");
  if (!input.frame || !input.frame->truth)
    return core::Status::error(id + ": the frame has no ground truth (only a simulated or surveyed sequence has one)");
  const core::GroundTruth& truth = *input.frame->truth;
  const std::vector<core::Detection>& detections = *input.detections;

  std::vector<std::size_t> pool;
  if (settings_.use_all_detections) {
    pool.resize(detections.size());
    for (std::size_t i = 0; i < pool.size(); ++i) pool[i] = i;
  } else {
    pool = input.candidates;
  }

  // Every (detection, visible LED) pair within the radius, and how many visible LEDs each
  // detection lies near.
  std::vector<Pairing> pairings;
  std::vector<int> leds_near(detections.size(), 0);
  for (const core::LedTruth& led : truth.leds) {
    if (!led.visible || !led.pixel.allFinite()) continue;
    const auto led_index = input.uuv->indexOf(led.led_id);
    if (!led_index) return core::Status::error(id + ": the truth names LED '" + led.led_id + "', which the model lacks");
    for (std::size_t index : pool) {
      if (index >= detections.size()) return core::Status::error(id + ": candidate out of range");
      const cv::Point2d& c = detections[index].centroid_px;
      const double distance_px = std::hypot(c.x - led.pixel.x(), c.y - led.pixel.y());
      if (!(distance_px <= settings_.match_radius_px)) continue;
      pairings.push_back({distance_px, index, *led_index});
      ++leds_near[index];
    }
  }
  std::sort(pairings.begin(), pairings.end(),
            [](const Pairing& a, const Pairing& b) { return a.distance_px < b.distance_px; });

  std::vector<bool> detection_taken(detections.size(), false);
  std::vector<bool> led_taken(input.uuv->leds.size(), false);
  std::vector<core::LedIdentity> identities;
  for (const Pairing& pairing : pairings) {
    if (leds_near[pairing.detection_index] > 1) continue;  // a blob of two LEDs names neither
    if (detection_taken[pairing.detection_index] || led_taken[pairing.led_index]) continue;
    detection_taken[pairing.detection_index] = true;
    led_taken[pairing.led_index] = true;
    identities.push_back({pairing.detection_index, pairing.led_index, 1.0, kTruthMethod, false});
  }
  return identities;
}

}  // namespace docksight::plugins::truth
