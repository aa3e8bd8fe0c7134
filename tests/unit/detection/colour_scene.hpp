#pragma once
// Synthetic colour frames of the kind a pool docking station gives: coloured LEDs with a white
// saturated core inside a wide coloured halo, green-brown water, lit white surfaces with
// straight edges, soft reflections of the LEDs on them. Values are stated in 8-bit units and
// scaled to the frame's full scale.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace docksight::testing {

struct HaloLed {
  cv::Point2d centre_px;
  double core_sigma_px = 1.5;
  double core_peak = 2000.0;          // white, far above full scale: a saturated core
  double halo_sigma_px = 7.0;
  double halo_peak = 500.0;           // times halo_bgr
  cv::Vec3d halo_bgr{1.0, 0.45, 0.3}; // blue
};

struct LitSurface {
  cv::Rect rect;                      // a lit white rectangle (straight edges)
  double level = 300.0;               // above 255: saturated
};

struct LitDisc {
  cv::Point2d centre_px;
  double radius_px = 40.0;
  double level = 240.0;
};

struct Reflection {
  cv::Point2d centre_px;
  double sigma_px = 10.0;
  double peak = 100.0;
  cv::Vec3d bgr{1.0, 0.45, 0.3};
};

struct ColourScene {
  cv::Size size{720, 576};
  cv::Vec3d water_bgr{55.0, 85.0, 70.0};  // green-brown
  double noise_sigma = 2.0;
  std::vector<HaloLed> leds;
  std::vector<LitSurface> surfaces;
  std::vector<LitDisc> discs;
  std::vector<Reflection> reflections;
  double edge_blur_sigma_px = 1.0;  // optics soften a surface's edges
  double full_scale = 255.0;
  std::uint64_t seed = 11;
};

// CV_8UC3 (full scale 255) or CV_16UC3 (any full scale, e.g. 4095 for 12 bits).
inline cv::Mat renderColour(const ColourScene& scene, int depth = CV_8U) {
  cv::Mat value(scene.size, CV_64FC3, cv::Scalar(scene.water_bgr[0], scene.water_bgr[1], scene.water_bgr[2]));
  // Surfaces first (they are behind the LEDs), their edges softened.
  cv::Mat surfaces(scene.size, CV_64FC1, cv::Scalar(0.0));
  cv::Mat covered(scene.size, CV_64FC1, cv::Scalar(0.0));
  for (const LitSurface& s : scene.surfaces) {
    surfaces(s.rect).setTo(s.level);
    covered(s.rect).setTo(1.0);
  }
  for (const LitDisc& d : scene.discs) {
    cv::circle(surfaces, cv::Point(cvRound(d.centre_px.x), cvRound(d.centre_px.y)), cvRound(d.radius_px),
               cv::Scalar(d.level), cv::FILLED);
    cv::circle(covered, cv::Point(cvRound(d.centre_px.x), cvRound(d.centre_px.y)), cvRound(d.radius_px),
               cv::Scalar(1.0), cv::FILLED);
  }
  if (scene.edge_blur_sigma_px > 0.0) {
    cv::GaussianBlur(surfaces, surfaces, cv::Size(), scene.edge_blur_sigma_px);
    cv::GaussianBlur(covered, covered, cv::Size(), scene.edge_blur_sigma_px);
  }
  for (int y = 0; y < scene.size.height; ++y) {
    cv::Vec3d* row = value.ptr<cv::Vec3d>(y);
    const double* lit = surfaces.ptr<double>(y);
    const double* cover = covered.ptr<double>(y);
    for (int x = 0; x < scene.size.width; ++x) {
      cv::Vec3d v = row[x] * (1.0 - cover[x]) + cv::Vec3d(lit[x], lit[x], lit[x]);
      for (const Reflection& r : scene.reflections) {
        const double dx = x - r.centre_px.x, dy = y - r.centre_px.y;
        v += r.bgr * (r.peak * std::exp(-(dx * dx + dy * dy) / (2.0 * r.sigma_px * r.sigma_px)));
      }
      for (const HaloLed& led : scene.leds) {
        const double dx = x - led.centre_px.x, dy = y - led.centre_px.y;
        const double r2 = dx * dx + dy * dy;
        if (r2 > 64.0 * led.halo_sigma_px * led.halo_sigma_px) continue;
        v += led.halo_bgr * (led.halo_peak * std::exp(-r2 / (2.0 * led.halo_sigma_px * led.halo_sigma_px)));
        const double core = led.core_peak * std::exp(-r2 / (2.0 * led.core_sigma_px * led.core_sigma_px));
        v += cv::Vec3d(core, core, core);
      }
      row[x] = v;
    }
  }
  if (scene.noise_sigma > 0.0) {
    cv::Mat noise(scene.size, CV_64FC3);
    cv::RNG rng(scene.seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, scene.noise_sigma);
    value += noise;
  }
  value *= scene.full_scale / 255.0;
  cv::Mat clipped = cv::min(cv::max(value, 0.0), scene.full_scale);
  cv::Mat out;
  clipped.convertTo(out, CV_MAKETYPE(depth, 3));
  return out;
}

// A ring of `count` LEDs around the frame's centre, its radius and the LEDs' sizes in
// proportion to `scale` (a camera's focal length over the reference's), centres off the grid.
inline std::vector<HaloLed> ledRing(cv::Size size, int count, double scale) {
  std::vector<HaloLed> leds;
  const double radius_px = 120.0 * scale;
  for (int i = 0; i < count; ++i) {
    const double angle = 2.0 * CV_PI * i / count + 0.1;
    HaloLed led;
    led.centre_px = {size.width / 2.0 + 0.37 + radius_px * std::cos(angle),
                     size.height / 2.0 - 0.21 + radius_px * std::sin(angle)};
    led.core_sigma_px *= scale;
    led.halo_sigma_px *= scale;
    leds.push_back(led);
  }
  return leds;
}

}  // namespace docksight::testing
