#pragma once
// Synthetic test images with known LED centres: Gaussian spots on a background, sensor noise,
// a bright ambient veil, a large saturated disc.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace docksight::testing {

struct Spot {
  cv::Point2d centre_px;
  double sigma_px = 1.5;
  double peak = 200.0;  // above the background
};

struct SyntheticScene {
  cv::Size size{320, 240};
  double background = 10.0;
  double noise_sigma = 2.0;
  // Ambient veil: adds veil_peak * exp(-((x - cx)^2 + (y - cy)^2) / (2 veil_sigma^2)).
  double veil_peak = 0.0;
  cv::Point2d veil_centre_px{0.0, 0.0};
  double veil_sigma_px = 80.0;
  std::vector<Spot> spots;
  // Saturated discs: centre and radius.
  std::vector<std::pair<cv::Point2d, double>> discs;
  double full_scale = 255.0;
  std::uint64_t seed = 7;
};

// Rendered in double precision and rounded to the requested depth (CV_8U or CV_16U).
inline cv::Mat render(const SyntheticScene& scene, int depth = CV_8U) {
  cv::Mat value(scene.size, CV_64F, cv::Scalar(scene.background));
  for (int y = 0; y < scene.size.height; ++y) {
    double* row = value.ptr<double>(y);
    for (int x = 0; x < scene.size.width; ++x) {
      double v = row[x];
      if (scene.veil_peak > 0.0) {
        const double dx = x - scene.veil_centre_px.x, dy = y - scene.veil_centre_px.y;
        v += scene.veil_peak * std::exp(-(dx * dx + dy * dy) / (2.0 * scene.veil_sigma_px * scene.veil_sigma_px));
      }
      for (const Spot& spot : scene.spots) {
        const double dx = x - spot.centre_px.x, dy = y - spot.centre_px.y;
        const double r2 = dx * dx + dy * dy;
        if (r2 < 36.0 * spot.sigma_px * spot.sigma_px) {
          v += spot.peak * std::exp(-r2 / (2.0 * spot.sigma_px * spot.sigma_px));
        }
      }
      row[x] = v;
    }
  }
  if (scene.noise_sigma > 0.0) {
    cv::Mat noise(scene.size, CV_64F);
    cv::RNG rng(scene.seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, scene.noise_sigma);
    value += noise;
  }
  // Saturation happens in the sensor, after the noise: saturated pixels are exactly full scale.
  for (const auto& [centre, radius] : scene.discs) {
    cv::circle(value, cv::Point(cvRound(centre.x), cvRound(centre.y)), cvRound(radius), cv::Scalar(scene.full_scale), cv::FILLED);
  }
  cv::Mat clipped = cv::min(cv::max(value, 0.0), scene.full_scale);
  cv::Mat out;
  clipped.convertTo(out, depth);
  return out;
}

// One feature (a Gaussian of `sigma_px` and `height`) either on the water (40, 640 x 480) or on a
// daylit band across the top 160 rows (115) mottled by bumps of 4-7 levels every 9 px (the one
// at the feature left out), as the barge's daylight looks near the surface. `centre` receives
// where the feature is.
inline cv::Mat mottledBandScene(bool band, double sigma_px, double height, cv::Point2d& centre) {
  cv::Mat level(480, 640, CV_32FC1, cv::Scalar(40.0));
  centre = cv::Point2d(320.0, band ? 80.0 : 300.0);
  const auto addBump = [&level](cv::Point2d at, double sigma, double peak) {
    const int reach = static_cast<int>(std::ceil(4.0 * sigma));
    for (int y = std::max(0, static_cast<int>(at.y) - reach); y <= std::min(level.rows - 1, static_cast<int>(at.y) + reach); ++y)
      for (int x = std::max(0, static_cast<int>(at.x) - reach); x <= std::min(level.cols - 1, static_cast<int>(at.x) + reach); ++x) {
        const double r2 = (x - at.x) * (x - at.x) + (y - at.y) * (y - at.y);
        level.at<float>(y, x) += static_cast<float>(peak * std::exp(-0.5 * r2 / (sigma * sigma)));
      }
  };
  if (band) {
    level(cv::Rect(0, 0, 640, 160)).setTo(115.0);
    cv::RNG rng(7);
    for (int y = 4; y < 160; y += 9)
      for (int x = 4; x < 640; x += 9)
        if (std::hypot(x - centre.x, y - centre.y) > 5.0)
          addBump({x + rng.uniform(-2.0, 2.0), y + rng.uniform(-2.0, 2.0)}, 3.5, rng.uniform(4.0, 7.0));
  }
  addBump(centre, sigma_px, height);
  cv::Mat image;
  level.convertTo(image, CV_8UC1);
  return image;
}

}  // namespace docksight::testing
