#include "docksight/calibration/calibration.hpp"

#include <algorithm>

namespace docksight::core {

namespace {

// LEDs worth fitting: seen in at least this many observations (three coordinates each, and a
// margin so one stray pairing cannot set a position).
constexpr std::size_t kMinObservationsPerLed = 3;

}  // namespace

Result<CalibrationResult> calibrate(const std::vector<CalibrationFrame>& frames, const CameraModel& camera,
                                    const UuvModel& uuv, const CalibrationOptions& options) {
  if (frames.empty()) return Status::error("no frames with truth to calibrate on");
  CalibrationResult result;
  const CameraModel* current_camera = &camera;
  const UuvModel* current_uuv = &uuv;
  const int passes = std::max(1, options.association_passes);
  for (int pass = 0; pass < passes; ++pass) {
    LedAssociation association = associateLeds(frames, *current_camera, *current_uuv, options.gate_px);
    if (pass == 0) result.first_association = association.counts;
    if (association.observations.empty())
      return Status::error("no detection lies within " + shortNumber(options.gate_px) + " px of a visible LED (" +
                           std::to_string(association.counts.visible) + " visible, " +
                           std::to_string(association.counts.ambiguous) +
                           " ambiguous): no detections, or a believed model far from the truth (try a wider --gate-px)");
    std::vector<std::size_t> per_led(uuv.leds.size(), 0);
    for (const auto& o : association.observations) ++per_led[o.led_index];
    std::vector<bool> observed(uuv.leds.size(), false);
    result.unobserved_leds.clear();
    for (std::size_t l = 0; l < uuv.leds.size(); ++l) {
      observed[l] = per_led[l] >= kMinObservationsPerLed;
      if (!observed[l]) result.unobserved_leds.push_back(uuv.leds[l].id);
    }
    auto parameters = CalibrationParameters::make(camera, uuv, options.selection, observed);
    if (!parameters) return parameters.status();
    // Every pass starts from the believed values: only the pairing changes between passes.
    auto fit = fitCalibration(frames, association.observations, camera, uuv, parameters.value(), options.fit);
    if (!fit) return fit.status();
    result.fit = std::move(fit).value();
    result.association = std::move(association);
    current_camera = &result.fit.camera;
    current_uuv = &result.fit.uuv;
  }
  result.believed = residualReport(frames, result.association.observations, result.fit.kept, camera, uuv);
  result.fitted =
      residualReport(frames, result.association.observations, result.fit.kept, result.fit.camera, result.fit.uuv);
  return result;
}

}  // namespace docksight::core
