#include "docksight/detection/scene_scale.hpp"

#include <algorithm>
#include <cmath>

namespace docksight::core {

double sceneScale(const CameraModel* camera) {
  if (camera == nullptr) return 1.0;
  const double focal_px = 0.5 * (camera->fx_px + camera->fy_px);
  if (!std::isfinite(focal_px) || focal_px <= 0.0) return 1.0;
  return focal_px / kReferenceFocalLength_px;
}

int scaledLength_px(int reference_px, double scale, int minimum) {
  if (scale == 1.0) return std::max(reference_px, minimum);  // exactly today's value
  const double scaled = reference_px * scale;
  // An odd kernel has a centre; an even one shifts what it erodes or dilates by half a pixel,
  // so odd lengths stay odd.
  const int length = reference_px % 2 == 1 ? 2 * static_cast<int>(std::lround((scaled - 1.0) / 2.0)) + 1
                                           : static_cast<int>(std::lround(scaled));
  return std::max(minimum, length);
}

double scaledArea_px(double reference_px, double scale) { return reference_px * scale * scale; }

}  // namespace docksight::core
