// ImageEffects::validate: the ranges of the image effects' parameters.
#include <cmath>

#include "docksight/simulator/simulator.hpp"

namespace docksight::core {

namespace {

std::optional<std::string> outOfRange(const char* name, double value, double max, const char* unit) {
  if (std::isfinite(value) && value >= 0.0 && value <= max) return std::nullopt;
  return std::string(name) + " must be between 0 and " + shortNumber(max) + unit + ", got " + shortNumber(value);
}

}  // namespace

std::optional<std::string> ImageEffects::validate() const {
  if (auto why = outOfRange("prnu_fraction", prnu_fraction, kMaxPrnu_fraction, "")) return why;
  if (auto why = outOfRange("dsnu_e", dsnu_e, kMaxDsnu_e, " e-")) return why;
  if (auto why = outOfRange("hot_pixel_fraction", hot_pixel_fraction, kMaxHotPixel_fraction, "")) return why;
  if (auto why = outOfRange("hot_pixel_dark_current_e_per_s", hot_pixel_dark_current_e_per_s,
                            kMaxHotPixelDarkCurrent_e_per_s, " e-/s")) {
    return why;
  }
  if (auto why = outOfRange("edge_psf_growth", edge_psf_growth, kMaxEdgePsfGrowth, "")) return why;
  return std::nullopt;
}

}  // namespace docksight::core
