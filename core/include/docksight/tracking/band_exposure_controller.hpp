#pragma once
// A controller that holds the largest LED blob inside the target band without hunting.
//
// Why it is steadier than the report's fixed step: the blob area of a blurred point source
// grows about linearly with log exposure (the area above a threshold of a Gaussian-like spot
// is 2 pi sigma^2 ln(peak / threshold)), so the controller works in log exposure, learns the
// elasticity d ln(area) / d ln(exposure) from its own steps, and aims at the band centre with a damped
// step instead of crossing the band with a fixed one. Hysteresis: it starts acting only when
// the area leaves the band and stops once it is within a tolerance of the centre; it reverses
// direction only after a hold time. Saturation and peak nudge the exposure gently inside the
// band (a blob that is all saturated is overexposed even at a good size; a dim peak risks the
// detector's certainty), on the side of the centre where the nudge agrees with the area.
#include "docksight/tracking/exposure_controller.hpp"

namespace docksight::core {

// Filled from the tracker's parameters (tracker_settings.cpp declares each one and its default).
struct BandExposureSettings final {
  double low_area_px{};
  double high_area_px{};
  double centre_tolerance_fraction{};  // of the band width: "arrived" around the centre
  double trigger_margin_fraction{};    // of the band width: act this far inside the band edges
  double gain{};                       // fraction of the model step taken
  double max_step_ratio{};             // largest exposure ratio (up or down) per command
  double reverse_hold_s{};             // no direction reversal sooner than this
  double prior_log_contrast{};         // ln(peak / threshold) for the first slope guess
  double slope_learning{};             // weight of a new slope observation
  double max_saturated_fraction{};     // above: nudge down
  double min_peak_fraction{};          // below: nudge up
  double nudge_ratio{};                // size of a nudge
  double max_unanswered_raise_ratio{}; // raises stop this far above where the blob last grew

  bool operator==(const BandExposureSettings&) const = default;
};

class BandExposureController final : public ExposureController {
 public:
  explicit BandExposureController(BandExposureSettings settings);

  std::string id() const override { return "band"; }
  double targetLowAreaPx() const override { return settings_.low_area_px; }
  double targetHighAreaPx() const override { return settings_.high_area_px; }
  std::optional<double> update(const ExposureMeasurement& measurement, const ExposureLimits& limits) override;
  void reset() override;

  // The learned slope d(area)/d(ln exposure) in px, 0 until known. For tests and the console.
  // Learned d ln(area) / d ln(exposure); 0 until two commands have been observed.
  double elasticity() const { return elasticity_; }

 private:
  BandExposureSettings settings_;
  bool active_ = false;
  double elasticity_ = 0.0;
  std::optional<double> last_area_px_;
  std::optional<int> last_track_id_;  // the LED the last measurement watched
  std::optional<int> previous_track_id_;  // the one it watched before that
  std::optional<double> last_log_exposure_;
  int last_direction_ = 0;  // +1 up, -1 down, 0 none yet
  double last_command_time_s_ = 0.0;
  // Where the watched blob last grew (ln exposure, area): a blob that stops growing as the
  // exposure rises is one exposure cannot help.
  std::optional<double> grew_at_log_exposure_;
  double grew_area_px_ = 0.0;
};

}  // namespace docksight::core
