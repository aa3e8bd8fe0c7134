#include "layout_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace docksight::plugins::geometry {

using namespace core;

namespace {

bool collinear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a;
  return ab.cross(ac).norm() <= 1e-9 * std::max(ab.squaredNorm(), ac.squaredNorm());
}

// The proper rigid motion that best carries `from[j]` onto `to[j]` (least squares, Kabsch).
RigidTransform fitMotion(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to) {
  Eigen::Vector3d from_mean = Eigen::Vector3d::Zero(), to_mean = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < from.size(); ++j) {
    from_mean += from[j];
    to_mean += to[j];
  }
  from_mean /= static_cast<double>(from.size());
  to_mean /= static_cast<double>(to.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t j = 0; j < from.size(); ++j) covariance += (to[j] - to_mean) * (from[j] - from_mean).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d correction = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0) correction(2, 2) = -1.0;
  RigidTransform motion;
  motion.rotation = svd.matrixU() * correction * svd.matrixV().transpose();
  motion.position_m = to_mean - motion.rotation * from_mean;
  return motion;
}

// The frame of a triangle (first edge, in-plane normal, plane normal), as P3P builds it.
Eigen::Matrix3d triangleFrame(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = (b - a).normalized();
  const Eigen::Vector3d e3 = (b - a).cross(c - a).normalized();
  Eigen::Matrix3d f;
  f.col(0) = e1;
  f.col(1) = e3.cross(e1);
  f.col(2) = e3;
  return f;
}

// Whether predictLed gives LED led_image[j] under the symmetric image of a pose what it gives
// LED j under the pose: true without a hull (then only the image border decides), else when
// the motion turns the hull's axis onto itself about the origin (the hull is symmetric end
// for end) and carries each LED's axis onto its image's, each to the survey tolerance.
bool keepsVisibility(const LayoutSymmetry& symmetry, const UuvModel& uuv, double tolerance_m) {
  if (!(uuv.hull.length_m > 0.0) || !(uuv.hull.radius_m > 0.0)) return true;
  const Eigen::Matrix3d& r = symmetry.motion.rotation;
  if (symmetry.motion.position_m.norm() > tolerance_m) return false;
  // The hull's ends may move sideways by the tolerance.
  const Eigen::Vector3d axis_image = r * Eigen::Vector3d::UnitX();
  if (Eigen::Vector2d(axis_image.y(), axis_image.z()).norm() * 0.5 * uuv.hull.length_m > tolerance_m) return false;
  // An LED's line of sight starts a centimetre along its axis: a small turn of the axis moves
  // that start by far less than the tolerance.
  constexpr double kAxisTolerance_rad = 0.05;
  const auto axis = [](const Led& led) {
    return led.direction.norm() > 0.0 ? Eigen::Vector3d(led.direction.normalized()) : Eigen::Vector3d::UnitX();
  };
  for (std::size_t j = 0; j < uuv.leds.size(); ++j)
    if ((r * axis(uuv.leds[j]) - axis(uuv.leds[symmetry.led_image[j]])).norm() > kAxisTolerance_rad) return false;
  return true;
}

}  // namespace

bool LayoutAnalysis::describes(const UuvModel& uuv, double tolerance_m) const {
  if (tolerance_m != symmetry_tolerance_m || uuv.leds.size() != positions_m.size()) return false;
  if (uuv.hull.length_m != hull.length_m || uuv.hull.radius_m != hull.radius_m) return false;
  for (std::size_t j = 0; j < positions_m.size(); ++j)
    if (uuv.leds[j].position_m != positions_m[j] || uuv.leds[j].direction != directions[j]) return false;
  return true;
}

Result<LayoutAnalysis> analyseLayout(const UuvModel& uuv, double symmetry_tolerance_m, std::size_t max_leds) {
  const std::size_t n = uuv.leds.size();
  if (n < 3 || n > max_leds)
    return Status::error("the layout rule handles models of 3 to " + std::to_string(max_leds) + " LEDs, this one has " +
                         std::to_string(n));
  if (!(symmetry_tolerance_m >= 0.0)) return Status::error("the symmetry tolerance must be non-negative");
  LayoutAnalysis analysis;
  analysis.symmetry_tolerance_m = symmetry_tolerance_m;
  analysis.hull = uuv.hull;
  for (const Led& led : uuv.leds) {
    if (!led.position_m.allFinite()) return Status::error("LED '" + led.id + "' has a non-finite position");
    analysis.positions_m.push_back(led.position_m);
    analysis.directions.push_back(led.direction);
  }
  const auto& p = analysis.positions_m;

  // The widest triangle is the best conditioned base for finding the symmetries.
  std::array<std::size_t, 3> base{};
  double base_area = 0.0;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c) {
        const double area = (p[b] - p[a]).cross(p[c] - p[a]).norm();
        if (area > base_area) {
          base_area = area;
          base = {a, b, c};
        }
      }
  if (!(base_area > 0.0) || collinear(p[base[0]], p[base[1]], p[base[2]]))
    return Status::error("the model's LEDs are collinear");

  // Every symmetry carries the base triangle onto a congruent ordered triple; each such triple
  // gives a motion, kept when it carries every LED onto a distinct LED.
  const double side_tolerance_m = 2.0 * symmetry_tolerance_m;
  const auto distance = [&](std::size_t i, std::size_t j) { return (p[i] - p[j]).norm(); };
  const Eigen::Matrix3d base_frame = triangleFrame(p[base[0]], p[base[1]], p[base[2]]);
  const Eigen::Vector3d base_centre = (p[base[0]] + p[base[1]] + p[base[2]]) / 3.0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t k = 0; k < n; ++k) {
        if (i == j || j == k || i == k) continue;
        if (std::abs(distance(i, j) - distance(base[0], base[1])) > side_tolerance_m ||
            std::abs(distance(i, k) - distance(base[0], base[2])) > side_tolerance_m ||
            std::abs(distance(j, k) - distance(base[1], base[2])) > side_tolerance_m)
          continue;
        const Eigen::Matrix3d rotation = triangleFrame(p[i], p[j], p[k]) * base_frame.transpose();
        const Eigen::Vector3d shift = (p[i] + p[j] + p[k]) / 3.0 - rotation * base_centre;
        LayoutSymmetry symmetry;
        symmetry.led_image.assign(n, n);
        std::vector<bool> taken(n, false);
        bool maps = true;
        for (std::size_t l = 0; l < n && maps; ++l) {
          const Eigen::Vector3d moved = rotation * p[l] + shift;
          std::size_t nearest = n;
          double nearest_m = std::numeric_limits<double>::infinity();
          for (std::size_t q = 0; q < n; ++q) {
            const double d = (moved - p[q]).norm();
            if (d < nearest_m) {
              nearest_m = d;
              nearest = q;
            }
          }
          // The lever arm from the base triangle can double a survey error.
          maps = nearest_m <= side_tolerance_m && !taken[nearest];
          if (maps) {
            taken[nearest] = true;
            symmetry.led_image[l] = nearest;
          }
        }
        if (!maps) continue;
        bool identity = true;
        for (std::size_t l = 0; l < n; ++l) identity = identity && symmetry.led_image[l] == l;
        if (identity) continue;
        const bool known = std::any_of(analysis.symmetries.begin(), analysis.symmetries.end(),
                                       [&](const LayoutSymmetry& s) { return s.led_image == symmetry.led_image; });
        if (known) continue;
        std::vector<Eigen::Vector3d> images(n);
        for (std::size_t l = 0; l < n; ++l) images[l] = p[symmetry.led_image[l]];
        symmetry.motion = fitMotion(p, images);
        symmetry.keeps_visibility = keepsVisibility(symmetry, uuv, side_tolerance_m);
        analysis.symmetries.push_back(std::move(symmetry));
      }

  // One seed triple per class of ordered triples that the symmetries carry onto one another.
  std::vector<bool> covered(n * n * n, false);
  const auto index = [n](std::size_t a, std::size_t b, std::size_t c) { return (a * n + b) * n + c; };
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      for (std::size_t c = 0; c < n; ++c) {
        if (a == b || b == c || a == c || covered[index(a, b, c)] || collinear(p[a], p[b], p[c])) continue;
        analysis.seed_triples.push_back({a, b, c});
        covered[index(a, b, c)] = true;
        for (const LayoutSymmetry& s : analysis.symmetries)
          covered[index(s.led_image[a], s.led_image[b], s.led_image[c])] = true;
      }
  return analysis;
}

}  // namespace docksight::plugins::geometry
