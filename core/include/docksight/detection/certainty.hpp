#pragma once
// The report's certainty rules (ALGORITHMS section 4) as pure functions.
namespace docksight::core {

// Threshold candidates. With the report's numbers (8-bit, full scale 255):
//   mean >= 90 % of full scale and area >= 10 px: 1.0
//   mean >= 70 % of full scale and area >= 20 px: 1.0
//   otherwise, area >= 20 px: mean / full scale
//   otherwise (area < 20 px): (area / 20) * (mean / full scale)
// Filled from the threshold detector's parameters (its metadata.json declares each one, with
// the report's values as defaults).
struct ThresholdCertaintyRules final {
  double bright_fraction{};     // of full scale
  double bright_min_area_px{};
  double medium_fraction{};     // of full scale
  double medium_min_area_px{};
  double full_area_px{};        // below this area certainty scales with area
};

double thresholdCertainty(double mean_intensity, double area_px, double full_scale,
                          const ThresholdCertaintyRules& rules);

// Gradient candidates: gradient / maximum possible gradient, times a weight (lowered as
// docking progresses). Clamped to [0, 1]; 0 when max_gradient is not positive.
double gradientCertainty(double gradient, double max_gradient, double weight);

}  // namespace docksight::core
