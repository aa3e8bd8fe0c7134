#include "dock_structures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "random.hpp"

namespace docksight::core::simulator {

namespace {

constexpr double kNoHit = std::numeric_limits<double>::infinity();
constexpr double kEpsilon_m = 1e-6;
// Brightness of the walls relative to the floor: the pool is lit from above.
constexpr double kWallShading = 0.8;

// What a line of sight ends on: its distance and the surface's radiance per channel.
struct Hit final {
  double distance_m = kNoHit;
  std::array<double, 3> radiance_bgr{0.0, 0.0, 0.0};
};

// Brightness of a tiled surface at surface coordinates (a, b): tiles with their own slight
// brightness, separated by darker grout lines.
double tileShade(const BrightStructures& s, double a, double b, std::uint64_t salt) {
  const double ia = std::floor(a / s.tile_size_m), ib = std::floor(b / s.tile_size_m);
  const double fa = a - ia * s.tile_size_m, fb = b - ib * s.tile_size_m;
  const double half_grout = 0.5 * s.grout_width_m;
  if (fa < half_grout || fa > s.tile_size_m - half_grout || fb < half_grout || fb > s.tile_size_m - half_grout)
    return s.grout_shading;
  std::uint64_t state = salt ^ (static_cast<std::uint64_t>(static_cast<std::int64_t>(ia)) * 0x9E3779B97F4A7C15ull) ^
                        (static_cast<std::uint64_t>(static_cast<std::int64_t>(ib)) * 0xC2B2AE3D27D4EB4Full);
  // Uniform within +-sqrt(3) RMS units: a spread of RMS tile_variation.
  const double u = static_cast<double>(splitMix64(state) >> 11) * 0x1.0p-53;
  return 1.0 + s.tile_variation * std::sqrt(3.0) * (2.0 * u - 1.0);
}

void setGrey(Hit& hit, double distance_m, double radiance_nit) {
  hit.distance_m = distance_m;
  hit.radiance_bgr = {radiance_nit, radiance_nit, radiance_nit};
}

// The dock: face plate at x = 0 (mouth-relative body axes), the funnel behind it. `o` the
// camera, `d` the ray direction, both relative to the mouth's centre.
bool traceDock(const BrightStructures& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
               const std::vector<ReflectionSpot>& spots, const Eigen::Vector3d& mouth, Hit& hit) {
  if (!(o.x() > 0.0) || !(d.x() < 0.0)) return false;  // seen from behind or along the plate: not drawn
  const double t0 = -o.x() / d.x();
  const Eigen::Vector3d front = o + t0 * d;
  const double r = std::hypot(front.y(), front.z());
  if (r > s.plate_radius_m) return false;
  if (r >= s.mouth_radius_m) {
    setGrey(hit, t0, s.plate_radiance_nit);
    return true;
  }
  // Inside the mouth: the funnel wall, radius R(x) = R_m + k x for -D <= x <= 0, or the back plate.
  const double k = (s.mouth_radius_m - s.back_radius_m) / s.funnel_depth_m;
  double t_hit = (-s.funnel_depth_m - o.x()) / d.x();
  double shade = 1.0;
  // (o_y + t d_y)^2 + (o_z + t d_z)^2 = (R_m + k (o_x + t d_x))^2
  const double rm = s.mouth_radius_m + k * o.x();
  const double a = d.y() * d.y() + d.z() * d.z() - k * k * d.x() * d.x();
  const double b = 2.0 * (o.y() * d.y() + o.z() * d.z() - rm * k * d.x());
  const double c = o.y() * o.y() + o.z() * o.z() - rm * rm;
  const double disc = b * b - 4.0 * a * c;
  if (disc >= 0.0 && std::abs(a) > 1e-12) {
    const double root = std::sqrt(disc);
    for (double t : {(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)}) {
      if (!(t > t0 + kEpsilon_m) || !(t < t_hit)) continue;
      const double x = o.x() + t * d.x();
      if (x > 0.0 || x < -s.funnel_depth_m) continue;
      if (s.mouth_radius_m + k * x < 0.0) continue;  // the cone's mirror sheet
      t_hit = t;
      // Brighter deeper in: the dock's lamps sit behind the funnel.
      shade = s.rim_shading + (1.0 - s.rim_shading) * (-x / s.funnel_depth_m);
    }
  }
  const Eigen::Vector3d point = o + t_hit * d;
  double spot_total = 0.0;
  std::array<double, 3> spot_bgr{0.0, 0.0, 0.0};
  const double inv_r2 = 1.0 / (s.reflection_radius_m * s.reflection_radius_m);
  for (const ReflectionSpot& spot : spots) {
    const double d2 = (point + mouth - spot.centre_body_m).squaredNorm() * inv_r2;
    if (d2 > 9.0) continue;
    const double value = spot.radiance_nit * std::exp(-d2);
    spot_total += value;
    for (std::size_t ch = 0; ch < 3; ++ch) spot_bgr[ch] += value * spot.colour_bgr[ch];
  }
  hit.distance_m = t_hit;
  const double interior = s.interior_radiance_nit * shade;
  for (std::size_t ch = 0; ch < 3; ++ch) hit.radiance_bgr[ch] = interior + (spot_total > 0.0 ? spot_bgr[ch] : 0.0);
  return true;
}

// The pool: wall behind (x = -W), floor below (z = +F), side walls (y = +-P), tiled.
void tracePool(const BrightStructures& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, Hit& hit) {
  double best = kNoHit;
  double shade = 0.0;
  const auto consider = [&](double t, double a, double b, double lighting, std::uint64_t salt) {
    if (!(t > kEpsilon_m) || !(t < best)) return;
    best = t;
    shade = lighting * tileShade(s, a, b, salt);
  };
  if (d.x() < 0.0) {
    const double t = (-s.wall_distance_m - o.x()) / d.x();
    consider(t, o.y() + t * d.y(), o.z() + t * d.z(), kWallShading, 0xB0A7ull);
  }
  if (d.z() > 0.0) {
    const double t = (s.floor_depth_m - o.z()) / d.z();
    consider(t, o.x() + t * d.x(), o.y() + t * d.y(), 1.0, 0xF100ull);
  }
  if (d.y() != 0.0) {
    const double side = d.y() > 0.0 ? s.side_wall_m : -s.side_wall_m;
    const double t = (side - o.y()) / d.y();
    consider(t, o.x() + t * d.x(), o.z() + t * d.z(), kWallShading, d.y() > 0.0 ? 0x51DEull : 0x51DFull);
  }
  if (best < kNoHit) {
    // Above the water's surface there is no wall: such a line of sight sees the veil.
    if (o.z() + best * d.z() < -s.surface_height_m) return;
    setGrey(hit, best, s.tile_radiance_nit * shade);
  }
}

}  // namespace

void DockStructures::prepare(const CameraModel& camera) {
  if (camera.width_px == width_ && camera.height_px == height_ && !rays_.empty()) return;
  width_ = camera.width_px;
  height_ = camera.height_px;
  rays_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), Eigen::Vector3f::Zero());
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      if (const auto ray = camera.unproject(Eigen::Vector2d(x, y)))
        rays_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)] =
            ray->direction.cast<float>();
    }
  }
}

Eigen::Vector3d DockStructures::reflectionCentre_body_m(const BrightStructures& s, const Eigen::Vector3d& led_body_m) {
  const Eigen::Vector3d relative = led_body_m - s.mouth_body_m;
  const double r = std::hypot(relative.y(), relative.z());
  const double depth = std::min(0.1, 0.5 * s.funnel_depth_m);
  const double k = (s.mouth_radius_m - s.back_radius_m) / s.funnel_depth_m;
  const double wall = s.mouth_radius_m - k * depth;
  const double cy = r > 1e-9 ? relative.y() / r : 0.0, cz = r > 1e-9 ? relative.z() / r : 1.0;
  return s.mouth_body_m + Eigen::Vector3d(-depth, wall * cy, wall * cz);
}

void DockStructures::render(const Pose& pose, const SceneConditions& conditions, const std::vector<ReflectionSpot>& spots,
                            const std::vector<double>& veil_nit_by_row, const std::array<double, 3>& attenuation_bgr_per_m,
                            cv::Mat3f& radiance_bgr) const {
  radiance_bgr.create(height_, width_);
  const BrightStructures& s = conditions.structures;
  const Eigen::Matrix3d to_body = pose.rotation().transpose();
  const Eigen::Vector3d camera_body = to_body * (-pose.position_m);
  const Eigen::Vector3d o = camera_body - s.mouth_body_m;
  const std::array<double, 3>& veil_colour = conditions.water_colour.veil_colour_bgr;
  for (int y = 0; y < height_; ++y) {
    cv::Vec3f* out = radiance_bgr.ptr<cv::Vec3f>(y);
    const double veil = veil_nit_by_row[static_cast<std::size_t>(y)];
    for (int x = 0; x < width_; ++x) {
      const Eigen::Vector3f& ray = rays_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)];
      Hit hit;
      if (ray.x() > 0.0f) {
        const Eigen::Vector3d d = to_body * ray.cast<double>();
        if (!traceDock(s, o, d, spots, s.mouth_body_m, hit)) tracePool(s, o, d, hit);
      }
      for (std::size_t ch = 0; ch < 3; ++ch) {
        const double water = veil * veil_colour[ch];
        double value = water;
        if (hit.distance_m < kNoHit) {
          const double transmitted = std::exp(-attenuation_bgr_per_m[ch] * hit.distance_m);
          value = hit.radiance_bgr[ch] * transmitted + water * (1.0 - transmitted);
        }
        out[x][static_cast<int>(ch)] = static_cast<float>(value);
      }
    }
  }
}

}  // namespace docksight::core::simulator
