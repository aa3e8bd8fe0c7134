#pragma once
// The camera's intrinsic model: pinhole with calibration constant C (or fx, fy) in pixels,
// principal point (p0, q0), optional Brown distortion and optional flat-port refraction.
// Pinhole: P = (p - p0) / C = mu / xi, Q = (q - q0) / C = nu / xi (ALGORITHMS section 6).
// With refraction the focal constants keep their in-water (paraxial) meaning, C = n x', and
// the exact Snell ray through the flat port replaces the paraxial one (ALGORITHMS section 9).
#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "docksight/camera_uncertainty.hpp"

namespace docksight::core {

// Beyond these a camera model is refused as implausible: an image larger than any docking
// camera's (its frames could not be allocated), distortion coefficients no lens has.
inline constexpr double kMaxImagePixels = 64.0e6;
inline constexpr double kMaxDistortionCoefficient = 100.0;
// A port leaning further than this from the optical axis is a mounting no camera has.
inline constexpr double kMaxPortTilt_deg = 30.0;

// Bgr16: three 16-bit channels (a colour camera read out at 10 to 16 bits).
enum class PixelFormat { Mono8 = 1, Mono16, Bgr8, Bgr16 };

// True for the three-channel formats.
bool isColour(PixelFormat format);

std::string toString(PixelFormat format);
std::optional<PixelFormat> pixelFormatFromString(const std::string& text);

struct BrownDistortion final {
  // OpenCV's order: k1, k2, p1, p2, k3, applied to normalised (P, Q) coordinates.
  std::array<double, 5> k{0.0, 0.0, 0.0, 0.0, 0.0};
};

struct FlatPortRefraction final {
  double water_index = 1.33;      // n; the camera side of the port is air
  double port_distance_m = 0.0;   // lens centre to the port along the optical axis
  // How far the port's normal leans from the optical axis towards +mu and towards +nu (a port
  // not mounted square to the lens). The port plane still crosses the axis at port_distance_m.
  // Zero (the usual case) keeps the axially symmetric model.
  double tilt_mu_rad = 0.0;
  double tilt_nu_rad = 0.0;

  bool isTilted() const { return tilt_mu_rad != 0.0 || tilt_nu_rad != 0.0; }
};

struct Ray final {
  Eigen::Vector3d origin_m;   // where the ray enters the water (the sensor centre for pinhole)
  Eigen::Vector3d direction;  // unit vector in camera axes, direction.x() > 0
};

class CameraModel final {
 public:
  CameraModel() = default;
  CameraModel(int width_px, int height_px, double p0_px, double q0_px, double fx_px, double fy_px);

  int width_px = 696;
  int height_px = 520;
  double p0_px = 348.0;
  double q0_px = 260.0;
  double fx_px = 956.0;
  double fy_px = 956.0;
  std::optional<BrownDistortion> distortion;
  std::optional<FlatPortRefraction> refraction;
  PixelFormat pixel_format = PixelFormat::Mono8;
  // What a calibration says of these values' accuracy; empty: unknown (projection ignores it).
  std::optional<CameraUncertainty> uncertainty;

  // Camera point (xi, mu, nu) to pixel (p, q). Empty when the point is not in front of the
  // camera (xi <= 0) or the ray cannot leave the port (total internal reflection).
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& camera_point_m) const;
  // Pixel to the ray of camera points that project onto it. Empty for non-finite pixels.
  std::optional<Ray> unproject(const Eigen::Vector2d& pixel) const;
  // Pixel to the report's (P, Q) = (mu / xi, nu / xi) of the in-water ray, distortion removed
  // and refraction undone: the quantities Annex A works with. Exact for a pinhole or a port at
  // distance 0; with a port distance d the ray starts d tan(theta') off axis, a parallax of
  // about d / range that the solvers' refinement removes by using project(). Empty for
  // non-finite pixels or pixels no in-water ray reaches.
  std::optional<Eigen::Vector2d> normalised(const Eigen::Vector2d& pixel) const;

  bool contains(const Eigen::Vector2d& pixel) const;
  // Horizontal full field of view in water.
  double horizontalFov_rad() const;
  // Empty when the model is usable, otherwise the reason it is not.
  std::optional<std::string> validate() const;

 private:
  Eigen::Vector2d distort(const Eigen::Vector2d& normalised) const;
  // The tilted-port path (camera_model_tilted_port.cpp): the in-water ray of an image-plane
  // point, and the image-plane point whose ray passes through a camera point.
  std::optional<Ray> tiltedPortRay(const Eigen::Vector2d& image_plane) const;
  std::optional<Eigen::Vector2d> tiltedPortImagePlane(const Eigen::Vector3d& camera_point_m) const;
  // Empty where the lens model has no inverse (beyond the fold of a strongly distorting lens:
  // the iteration does not settle on a point that distorts back to `distorted`).
  std::optional<Eigen::Vector2d> undistort(const Eigen::Vector2d& distorted) const;
};

}  // namespace docksight::core
