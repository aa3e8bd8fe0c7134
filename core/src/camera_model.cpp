#include "docksight/camera_model.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "docksight/units.hpp"

namespace docksight::core {

std::string toString(PixelFormat format) {
  switch (format) {
    case PixelFormat::Mono8: return "mono8";
    case PixelFormat::Mono16: return "mono16";
    case PixelFormat::Bgr8: return "bgr8";
    case PixelFormat::Bgr16: return "bgr16";
  }
  return "unknown";
}

bool isColour(PixelFormat format) { return format == PixelFormat::Bgr8 || format == PixelFormat::Bgr16; }

std::optional<PixelFormat> pixelFormatFromString(const std::string& text) {
  if (text == "mono8") return PixelFormat::Mono8;
  if (text == "mono16") return PixelFormat::Mono16;
  if (text == "bgr8") return PixelFormat::Bgr8;
  if (text == "bgr16") return PixelFormat::Bgr16;
  return std::nullopt;
}

CameraModel::CameraModel(int width, int height, double p0, double q0, double fx, double fy)
    : width_px(width), height_px(height), p0_px(p0), q0_px(q0), fx_px(fx), fy_px(fy) {}

Eigen::Vector2d CameraModel::distort(const Eigen::Vector2d& n) const {
  if (!distortion) return n;
  const auto& k = distortion->k;
  const double x = n.x(), y = n.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
  return {x * radial + 2.0 * k[2] * x * y + k[3] * (r2 + 2.0 * x * x),
          y * radial + k[2] * (r2 + 2.0 * y * y) + 2.0 * k[3] * x * y};
}

std::optional<Eigen::Vector2d> CameraModel::undistort(const Eigen::Vector2d& d) const {
  if (!distortion) return d;
  // Fixed-point iteration on n = (d - tangential(n)) / radial(n); converges for the moderate
  // distortion of real lenses. Stops early once the residual is far below a pixel.
  const auto& k = distortion->k;
  Eigen::Vector2d n = d;
  constexpr int kMaxIterations = 50;
  for (int i = 0; i < kMaxIterations && n.allFinite(); ++i) {
    const double x = n.x(), y = n.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
    const double dx = 2.0 * k[2] * x * y + k[3] * (r2 + 2.0 * x * x);
    const double dy = k[2] * (r2 + 2.0 * y * y) + 2.0 * k[3] * x * y;
    const Eigen::Vector2d next((d.x() - dx) / radial, (d.y() - dy) / radial);
    if ((next - n).squaredNorm() < 1e-30) {
      n = next;
      break;
    }
    n = next;
  }
  // A strong or unusual lens can make the iteration wander or diverge: only a point that
  // distorts back onto the pixel (to a millionth of the focal length) is an answer.
  if (!n.allFinite() || (distort(n) - d).norm() > 1e-6 * std::max(1.0, d.norm())) return std::nullopt;
  return n;
}

namespace {

// Air-side tangent of the refracted ray for an in-water tangent t: n sin(theta_w) = sin(theta_a).
// Empty when the water ray is beyond the critical angle and cannot reach the lens.
std::optional<double> airTangent(double water_tangent, double n) {
  const double sin_air = n * water_tangent / std::sqrt(1.0 + water_tangent * water_tangent);
  if (!(sin_air < 1.0)) return std::nullopt;
  return sin_air / std::sqrt(1.0 - sin_air * sin_air);
}

}  // namespace

std::optional<Eigen::Vector2d> CameraModel::project(const Eigen::Vector3d& x) const {
  if (!x.allFinite() || !(x.x() > 0.0)) return std::nullopt;
  Eigen::Vector2d image_plane;  // air-side tangents scaled so that the paraxial C applies
  if (!refraction) {
    image_plane = {x.y() / x.x(), x.z() / x.x()};
  } else if (refraction->isTilted()) {
    const auto traced = tiltedPortImagePlane(x);
    if (!traced) return std::nullopt;
    image_plane = *traced;
  } else {
    const double n = refraction->water_index;
    const double d = refraction->port_distance_m;
    if (!(x.x() > d)) return std::nullopt;  // between the lens and the port
    const double r = std::hypot(x.y(), x.z());
    if (r == 0.0) {
      image_plane = {0.0, 0.0};
    } else {
      // Solve d tan(theta_a) + (xi - d) tan(theta_w) = r for t = tan(theta_w) by Newton; the
      // left side rises monotonically with t, and the pinhole guess r / xi is close.
      double t = r / x.x();
      bool converged = false;
      constexpr int kMaxIterations = 30;
      for (int i = 0; i < kMaxIterations; ++i) {
        const auto ta = airTangent(t, n);
        if (!ta) { t *= 0.5; continue; }
        const double s = n * t / std::sqrt(1.0 + t * t);
        const double ds_dt = n / std::pow(1.0 + t * t, 1.5);
        const double dta_dt = ds_dt / std::pow(1.0 - s * s, 1.5);
        const double f = d * *ta + (x.x() - d) * t - r;
        const double step = f / (d * dta_dt + (x.x() - d));
        t -= step;
        if (t < 0.0) t = 0.0;
        if (std::abs(step) < 1e-15 * (1.0 + t)) { converged = true; break; }
      }
      const auto ta = airTangent(t, n);
      if (!converged || !ta) return std::nullopt;
      const double scale = *ta / n / r;  // C tan(theta_a) / n is the pixel radius
      image_plane = {x.y() * scale, x.z() * scale};
    }
  }
  const Eigen::Vector2d distorted = distort(image_plane);
  return Eigen::Vector2d(p0_px + fx_px * distorted.x(), q0_px + fy_px * distorted.y());
}

std::optional<Ray> CameraModel::unproject(const Eigen::Vector2d& pixel) const {
  if (!pixel.allFinite()) return std::nullopt;
  const auto undistorted = undistort(Eigen::Vector2d((pixel.x() - p0_px) / fx_px, (pixel.y() - q0_px) / fy_px));
  if (!undistorted) return std::nullopt;
  const Eigen::Vector2d image_plane = *undistorted;
  Ray ray;
  if (!refraction) {
    ray.origin_m = Eigen::Vector3d::Zero();
    ray.direction = Eigen::Vector3d(1.0, image_plane.x(), image_plane.y()).normalized();
    return ray;
  }
  if (refraction->isTilted()) return tiltedPortRay(image_plane);
  const double n = refraction->water_index;
  const double d = refraction->port_distance_m;
  const Eigen::Vector2d air = image_plane * n;  // air-side tangent components
  const double tan_air = air.norm();
  if (tan_air == 0.0) {
    ray.origin_m = Eigen::Vector3d(d, 0.0, 0.0);
    ray.direction = Eigen::Vector3d::UnitX();
    return ray;
  }
  const Eigen::Vector2d radial = air / tan_air;
  const double sin_water = tan_air / std::sqrt(1.0 + tan_air * tan_air) / n;
  const double cos_water = std::sqrt(1.0 - sin_water * sin_water);
  ray.origin_m = Eigen::Vector3d(d, d * air.x(), d * air.y());
  ray.direction = Eigen::Vector3d(cos_water, sin_water * radial.x(), sin_water * radial.y());
  return ray;
}

std::optional<Eigen::Vector2d> CameraModel::normalised(const Eigen::Vector2d& pixel) const {
  const auto ray = unproject(pixel);
  if (!ray) return std::nullopt;
  return Eigen::Vector2d(ray->direction.y() / ray->direction.x(), ray->direction.z() / ray->direction.x());
}

bool CameraModel::contains(const Eigen::Vector2d& pixel) const {
  return pixel.allFinite() && pixel.x() >= 0.0 && pixel.y() >= 0.0 && pixel.x() <= width_px - 1.0 &&
         pixel.y() <= height_px - 1.0;
}

double CameraModel::horizontalFov_rad() const {
  const auto left = normalised({0.0, q0_px});
  const auto right = normalised({width_px - 1.0, q0_px});
  if (!left || !right) return 0.0;
  return std::atan(right->x()) - std::atan(left->x());
}

std::optional<std::string> CameraModel::validate() const {
  std::ostringstream why;
  if (width_px < 2 || height_px < 2) why << "image size " << width_px << "x" << height_px << " is too small";
  else if (static_cast<double>(width_px) * static_cast<double>(height_px) > kMaxImagePixels)
    why << "image size " << width_px << "x" << height_px << " is larger than DockSight handles ("
        << kMaxImagePixels / 1.0e6 << " Mpx)";
  else if (!(std::isfinite(fx_px) && fx_px > 0.0 && std::isfinite(fy_px) && fy_px > 0.0))
    why << "focal length must be positive";
  else if (!(std::isfinite(p0_px) && std::isfinite(q0_px)))
    why << "principal point must be finite";
  else if (distortion) {
    for (double k : distortion->k)
      if (!(std::abs(k) <= kMaxDistortionCoefficient)) {
        why << "distortion coefficients must be finite and within +-" << kMaxDistortionCoefficient;
        break;
      }
  }
  if (why.tellp() == 0 && refraction) {
    if (!(refraction->water_index >= 1.0 && refraction->water_index <= 2.0))
      why << "water index " << refraction->water_index << " is outside 1..2";
    else if (!(refraction->port_distance_m >= 0.0 && refraction->port_distance_m < 1.0))
      why << "port distance " << refraction->port_distance_m << " m is outside 0..1 m";
    else if (!(std::abs(refraction->tilt_mu_rad) <= degToRad(kMaxPortTilt_deg) &&
               std::abs(refraction->tilt_nu_rad) <= degToRad(kMaxPortTilt_deg)))
      why << "port tilt must be finite and within +-" << kMaxPortTilt_deg << " deg";
  }
  if (why.tellp() == 0 && uncertainty) {
    if (auto problem = uncertainty->validate()) why << *problem;
    else if (uncertainty->port_distance_m && !refraction)
      why << "uncertainty port_distance_m is given but the camera has no refraction";
  }
  if (why.tellp() == 0) return std::nullopt;
  return why.str();
}

}  // namespace docksight::core
