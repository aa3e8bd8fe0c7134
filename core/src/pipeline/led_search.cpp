#include "led_search.hpp"

#include "docksight/pose/led_visibility.hpp"

namespace docksight::core {

std::vector<cv::Point2d> expectedLedPixels(const Pose& pose, const UuvModel& uuv, const CameraModel& camera,
                                           double hull_margin_m, double image_margin_px) {
  std::vector<cv::Point2d> pixels;
  if (!pose.isFinite()) return pixels;
  pixels.reserve(uuv.leds.size());
  const Eigen::Vector3d camera_in_body_m = cameraInBody_m(pose);
  for (const Led& led : uuv.leds) {
    const PredictedLed predicted = predictLed(pose, led, uuv.hull, camera, camera_in_body_m, hull_margin_m,
                                              image_margin_px);
    if (predicted.visibility == LedVisibility::Visible && predicted.pixel)
      pixels.emplace_back(predicted.pixel->x(), predicted.pixel->y());
  }
  return pixels;
}

}  // namespace docksight::core
