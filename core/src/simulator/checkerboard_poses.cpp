#include "docksight/simulator/checkerboard_poses.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "docksight/units.hpp"
#include "random.hpp"

namespace docksight::core {

namespace {

constexpr std::uint64_t kBoardPoseStream = 12;
constexpr int kMaxAttempts = 800;
// Attempts with the aim in its cell, then with the aim pulled towards the centre, at the
// frame's range; the rest at larger ranges.
constexpr int kAttemptsAtCell = 100;
constexpr int kAttemptsAtRange = 300;
// Squares (seen face-on) smaller than this at the farthest range drawn: the finder needs some.
constexpr double kFarSquare_px = 12.0;
// Beyond this angle between the line of sight and the board's normal the corner finder loses
// the squares to foreshortening.
constexpr double kMaxViewingAngle_deg = 65.0;
// Points checked along each side of the board (the lens and port bend straight edges).
constexpr int kEdgeChecks = 8;

// Cells of the 3 x 3 split: corners first so that even a short run reaches them.
constexpr std::array<std::array<int, 2>, 9> kCellOrder{{{0, 0}, {2, 2}, {2, 0}, {0, 2}, {1, 1}, {1, 0}, {1, 2}, {0, 1}, {2, 1}}};

// The board facing the camera upright: board x along mu (right), y along nu (down), z along xi.
Eigen::Matrix3d uprightFacingCamera() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitY();
  r.col(1) = Eigen::Vector3d::UnitZ();
  r.col(2) = Eigen::Vector3d::UnitX();
  return r;
}

std::vector<Eigen::Vector3d> pointsThatMustShow(const CheckerboardPattern& pattern) {
  std::vector<Eigen::Vector3d> points = pattern.corners_m();
  // The outer squares and half the white border around them: the finder needs to see white
  // beyond the outer squares.
  const double s = pattern.square_m;
  const double rim = s * (1.0 + 0.5 * pattern.border_squares);
  const double x0 = -rim, x1 = (pattern.columns - 1) * s + rim, y0 = -rim, y1 = (pattern.rows - 1) * s + rim;
  for (int k = 0; k <= kEdgeChecks; ++k) {
    const double f = static_cast<double>(k) / kEdgeChecks;
    points.emplace_back(x0 + f * (x1 - x0), y0, 0.0);
    points.emplace_back(x0 + f * (x1 - x0), y1, 0.0);
    points.emplace_back(x0, y0 + f * (y1 - y0), 0.0);
    points.emplace_back(x1, y0 + f * (y1 - y0), 0.0);
  }
  return points;
}

bool fitsInView(const CameraModel& camera, const CheckerboardPattern& pattern, const Pose& pose,
                const std::vector<Eigen::Vector3d>& points, const CheckerboardPoseLimits& limits) {
  const double margin = limits.margin_fraction * camera.width_px;
  for (const Eigen::Vector3d& point : points) {
    const auto pixel = camera.project(pose.toCamera(point));
    if (!pixel || pixel->x() < margin || pixel->y() < margin || pixel->x() > camera.width_px - 1.0 - margin ||
        pixel->y() > camera.height_px - 1.0 - margin)
      return false;
  }
  // Neighbouring inner corners far enough apart to find.
  for (int r = 0; r < pattern.rows; ++r) {
    for (int c = 0; c < pattern.columns; ++c) {
      const auto here = camera.project(pose.toCamera(pattern.corner_m(r * pattern.columns + c)));
      if (c + 1 < pattern.columns) {
        const auto right = camera.project(pose.toCamera(pattern.corner_m(r * pattern.columns + c + 1)));
        if ((*right - *here).norm() < limits.min_square_px) return false;
      }
      if (r + 1 < pattern.rows) {
        const auto below = camera.project(pose.toCamera(pattern.corner_m((r + 1) * pattern.columns + c)));
        if ((*below - *here).norm() < limits.min_square_px) return false;
      }
    }
  }
  return true;
}

}  // namespace

Result<std::vector<Pose>> checkerboardPoses(const CameraModel& camera, const CheckerboardPattern& pattern,
                                            std::size_t count, std::uint64_t seed,
                                            const CheckerboardPoseLimits& limits) {
  if (auto why = camera.validate()) return Status::error("camera model: " + *why);
  if (auto why = pattern.validate()) return Status::error("checkerboard: " + *why);
  if (!(limits.min_range_m > 0.0 && limits.max_range_m >= limits.min_range_m && limits.max_range_m <= 100.0))
    return Status::error("board ranges must satisfy 0 < min <= max <= 100 m, got " + shortNumber(limits.min_range_m) +
                         " to " + shortNumber(limits.max_range_m) + " m");
  if (!(limits.max_tilt_deg >= 0.0 && limits.max_tilt_deg <= 60.0 && limits.max_spin_deg >= 0.0 &&
        limits.max_spin_deg <= 180.0 && limits.margin_fraction >= 0.0 && limits.margin_fraction < 0.25 &&
        limits.min_square_px >= 0.0))
    return Status::error("board tilt must be 0-60 deg, spin 0-180 deg, margin 0-0.25 of the width");

  const std::vector<Eigen::Vector3d> points = pointsThatMustShow(pattern);
  const Eigen::Matrix3d upright = uprightFacingCamera();
  const Eigen::Vector2d image_centre(0.5 * (camera.width_px - 1), 0.5 * (camera.height_px - 1));
  std::vector<Pose> poses;
  poses.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    simulator::Xoshiro256 random(simulator::streamSeed(seed, k, kBoardPoseStream));
    const auto& cell = kCellOrder[k % kCellOrder.size()];
    // The frame's range, log-uniform (as many near views as far ones: the near ones show the
    // port's parallax), no farther than where the squares grow too small to find.
    const double far_m = std::clamp(camera.fx_px * pattern.square_m / kFarSquare_px, limits.min_range_m, limits.max_range_m);
    const double frame_range_m = limits.min_range_m * std::pow(far_m / limits.min_range_m, random.uniform());
    bool placed = false;
    for (int attempt = 0; attempt < kMaxAttempts && !placed; ++attempt) {
      // First the frame's range with the aim drifting from its cell towards the centre; then,
      // for a board too large to fit there, farther and farther.
      const double growth = std::clamp(static_cast<double>(attempt - kAttemptsAtRange) / (kMaxAttempts - kAttemptsAtRange),
                                       0.0, 1.0);
      const double range_m = frame_range_m + growth * (limits.max_range_m - frame_range_m);
      const double tilt_rad = degToRad(limits.max_tilt_deg) * random.uniform();
      const double tilt_axis_rad = 2.0 * std::numbers::pi * random.uniform();
      const double spin_rad = degToRad(limits.max_spin_deg) * (2.0 * random.uniform() - 1.0);
      Eigen::Vector2d aim((cell[0] + random.uniform()) / 3.0 * (camera.width_px - 1),
                          (cell[1] + random.uniform()) / 3.0 * (camera.height_px - 1));
      const double pull = attempt < kAttemptsAtRange
                              ? std::clamp(static_cast<double>(attempt - kAttemptsAtCell) / (kAttemptsAtRange - kAttemptsAtCell), 0.0, 1.0)
                              : random.uniform();
      aim = image_centre + (1.0 - pull) * (aim - image_centre);

      const Eigen::Vector3d tilt_axis(0.0, std::cos(tilt_axis_rad), std::sin(tilt_axis_rad));
      const Eigen::Matrix3d rotation = Eigen::AngleAxisd(tilt_rad, tilt_axis).toRotationMatrix() * upright *
                                       Eigen::AngleAxisd(spin_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const auto ray = camera.unproject(aim);
      if (!ray || !(ray->direction.x() > 0.0)) continue;
      const double along_m = (range_m - ray->origin_m.x()) / ray->direction.x();
      if (!(along_m > 0.0)) continue;
      const Eigen::Vector3d centre = ray->origin_m + along_m * ray->direction;
      // The printed face (normal -z) must face the camera squarely enough.
      const double facing = -rotation.col(2).dot(-centre.normalized());
      if (facing < std::cos(degToRad(kMaxViewingAngle_deg))) continue;
      const Pose pose = Pose::fromRotation(rotation, centre - rotation * pattern.centre_m());
      if (!fitsInView(camera, pattern, pose, points, limits)) continue;
      poses.push_back(pose);
      placed = true;
    }
    if (!placed)
      return Status::error("a " + pattern.patternText() + " board of " + shortNumber(pattern.square_m * 1000.0) +
                           " mm squares fits nowhere in the " + std::to_string(camera.width_px) + "x" +
                           std::to_string(camera.height_px) + " view at " + shortNumber(limits.min_range_m) + " to " +
                           shortNumber(limits.max_range_m) + " m (smaller squares, or a larger range)");
  }
  return poses;
}

}  // namespace docksight::core
