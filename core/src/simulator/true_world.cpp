#include "docksight/simulator/true_world.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

#include <QJsonArray>

#include "docksight/units.hpp"
#include "random.hpp"

namespace docksight::core {

using simulator::streamSeed;
using simulator::Xoshiro256;

namespace {

// One stream per use of the world seed, so that adding a term never moves another's draw, and
// none of them meets the renderer's noise streams (purposes 1 and 2 of the noise seed).
enum WorldStream : std::uint64_t {
  kFocalStream = 101,
  kPrincipalPointStream,
  kDistortionStream,
  kPortDistanceStream,
  kPortTiltStream,
  kLedPositionStream,
  kApparentCentreStream,
  kVibrationStream,
  kReferenceTruthStream,
};

// Standard normal deviates at full double precision (Box-Muller): the world is drawn a handful
// of times per run, so exactness matters more than speed here.
class NormalDraws final {
 public:
  NormalDraws(std::uint64_t world_seed, std::uint64_t index, WorldStream stream)
      : rng_(streamSeed(world_seed, index, stream)) {}
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = 0.0;
    while (!(u1 > 0.0)) u1 = rng_.uniform();
    const double u2 = rng_.uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    spare_ = radius * std::sin(2.0 * std::numbers::pi * u2);
    has_spare_ = true;
    return radius * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  Xoshiro256 rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// The same number for the same pose values, so that the frames of one barge pose share it.
std::uint64_t poseKey(const Pose& pose) {
  std::uint64_t key = 0x5DEECE66Dull;
  for (double value : {pose.position_m.x(), pose.position_m.y(), pose.position_m.z(), pose.roll_rad, pose.pitch_rad,
                       pose.yaw_rad}) {
    std::uint64_t state = key ^ std::bit_cast<std::uint64_t>(value == 0.0 ? 0.0 : value);  // -0 and +0 alike
    key = simulator::splitMix64(state);
  }
  return key;
}

QJsonArray pair(const Eigen::Vector2d& v) { return QJsonArray{v.x(), v.y()}; }

// A JSON number holds integers exactly only up to 2^53; larger seeds are written as text.
QJsonValue worldSeedJson(std::uint64_t seed) {
  constexpr std::uint64_t kExactLimit = 1ull << 53;
  if (seed <= kExactLimit) return static_cast<qint64>(seed);
  return QString::number(seed);
}

}  // namespace

Result<TrueWorld> drawTrueWorld(const CameraModel& believed_camera, const UuvModel& believed_uuv,
                                const ErrorBudget& budget, std::uint64_t world_seed) {
  TrueWorld world;
  world.camera = believed_camera;
  world.uuv = believed_uuv;
  TrueWorldDraw& drawn = world.drawn;
  const CameraErrorBudget& c = budget.camera;

  if (c.focal_fraction > 0.0) {
    drawn.focal_fraction = c.focal_fraction * NormalDraws(world_seed, 0, kFocalStream).next();
    world.camera.fx_px *= 1.0 + drawn.focal_fraction;
    world.camera.fy_px *= 1.0 + drawn.focal_fraction;
  }
  if (c.principal_point_px > 0.0) {
    NormalDraws draws(world_seed, 0, kPrincipalPointStream);
    drawn.principal_point_px.x() = c.principal_point_px * draws.next();
    drawn.principal_point_px.y() = c.principal_point_px * draws.next();
    world.camera.p0_px += drawn.principal_point_px.x();
    world.camera.q0_px += drawn.principal_point_px.y();
  }
  if (c.k1 > 0.0 || c.k2 > 0.0) {
    NormalDraws draws(world_seed, 0, kDistortionStream);
    drawn.k1 = c.k1 * draws.next();
    drawn.k2 = c.k2 * draws.next();
    BrownDistortion distortion = believed_camera.distortion.value_or(BrownDistortion{});
    distortion.k[0] += drawn.k1;
    distortion.k[1] += drawn.k2;
    world.camera.distortion = distortion;
  }
  if (world.camera.refraction && c.port_distance_m > 0.0) {
    drawn.port_distance_m = c.port_distance_m * NormalDraws(world_seed, 0, kPortDistanceStream).next();
    world.camera.refraction->port_distance_m = std::max(0.0, world.camera.refraction->port_distance_m + drawn.port_distance_m);
  }
  if (world.camera.refraction && c.port_tilt_deg > 0.0) {
    NormalDraws draws(world_seed, 0, kPortTiltStream);
    drawn.port_tilt_deg.x() = c.port_tilt_deg * draws.next();
    drawn.port_tilt_deg.y() = c.port_tilt_deg * draws.next();
    world.camera.refraction->tilt_mu_rad += degToRad(drawn.port_tilt_deg.x());
    world.camera.refraction->tilt_nu_rad += degToRad(drawn.port_tilt_deg.y());
  }

  const std::size_t n_leds = world.uuv.leds.size();
  drawn.led_offsets_m.assign(n_leds, Eigen::Vector3d::Zero());
  drawn.apparent_centre_m_per_rad.assign(n_leds, 0.0);
  for (std::size_t i = 0; i < n_leds; ++i) {
    Led& led = world.uuv.leds[i];
    if (budget.leds.position_mm > 0.0) {
      NormalDraws draws(world_seed, i, kLedPositionStream);
      for (int axis = 0; axis < 3; ++axis) drawn.led_offsets_m[i][axis] = 1e-3 * budget.leds.position_mm * draws.next();
      led.position_m += drawn.led_offsets_m[i];
    }
    if (budget.leds.apparent_centre_mm_per_rad > 0.0) {
      drawn.apparent_centre_m_per_rad[i] =
          1e-3 * budget.leds.apparent_centre_mm_per_rad * NormalDraws(world_seed, i, kApparentCentreStream).next();
      led.apparent_centre_m_per_rad += drawn.apparent_centre_m_per_rad[i];
    }
  }

  if (auto why = world.camera.validate())
    return Status::error("the error budget's true camera (world seed " + std::to_string(world_seed) +
                         ") is not a usable camera: " + *why);
  if (auto why = world.uuv.validate())
    return Status::error("the error budget's true UUV (world seed " + std::to_string(world_seed) +
                         ") is not a usable model: " + *why);
  return world;
}

Pose vibratedPose(const Pose& pose, const ErrorBudget& budget, std::uint64_t world_seed, std::uint64_t frame_index) {
  if (!(budget.camera_vibration_deg > 0.0)) return pose;
  NormalDraws draws(world_seed, frame_index, kVibrationStream);
  const double sigma = degToRad(budget.camera_vibration_deg);
  const Eigen::Vector3d turn(sigma * draws.next(), sigma * draws.next(), sigma * draws.next());
  if (!(turn.norm() > 0.0)) return pose;
  // The camera turned by R sees every point p at R^T p.
  const Eigen::Matrix3d camera_turn = Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix();
  return Pose::fromRotation(camera_turn.transpose() * pose.rotation(), camera_turn.transpose() * pose.position_m);
}

Pose referenceTruthPose(const Pose& pose, const ErrorBudget& budget, std::uint64_t world_seed) {
  const ReferenceTruthErrorBudget& r = budget.reference_truth;
  if (!(r.range_fraction > 0.0 || r.bearing_deg > 0.0 || r.elevation_deg > 0.0 || r.roll_deg > 0.0 ||
        r.pitch_deg > 0.0 || r.yaw_deg > 0.0))
    return pose;
  NormalDraws draws(world_seed, poseKey(pose), kReferenceTruthStream);
  const double range = pose.range_m() * (1.0 + r.range_fraction * draws.next());
  const double bearing = pose.bearing_rad() + degToRad(r.bearing_deg) * draws.next();
  const double elevation = pose.elevation_rad() + degToRad(r.elevation_deg) * draws.next();
  Pose stated = pose;
  stated.position_m = Pose::positionFromSpherical(range, bearing, elevation);
  stated.roll_rad = wrapAngle(pose.roll_rad + degToRad(r.roll_deg) * draws.next());
  stated.pitch_rad = pose.pitch_rad + degToRad(r.pitch_deg) * draws.next();
  stated.yaw_rad = wrapAngle(pose.yaw_rad + degToRad(r.yaw_deg) * draws.next());
  return stated;
}

QJsonObject trueWorldRecord(const ErrorBudget& budget, const std::string& budget_source, std::uint64_t world_seed,
                            const TrueWorld& world, const UuvModel& believed_uuv) {
  const TrueWorldDraw& d = world.drawn;
  QJsonArray leds;
  for (std::size_t i = 0; i < believed_uuv.leds.size() && i < d.led_offsets_m.size(); ++i) {
    const Eigen::Vector3d mm = 1e3 * d.led_offsets_m[i];
    leds.append(QJsonObject{{"id", QString::fromStdString(believed_uuv.leds[i].id)},
                            {"offset_mm", QJsonArray{mm.x(), mm.y(), mm.z()}},
                            {"apparent_centre_mm_per_rad", 1e3 * d.apparent_centre_m_per_rad[i]}});
  }
  const QJsonObject drawn{{"focal_fraction", d.focal_fraction},
                          {"principal_point_px", pair(d.principal_point_px)},
                          {"k1", d.k1},
                          {"k2", d.k2},
                          {"port_distance_m", d.port_distance_m},
                          {"port_tilt_deg", pair(d.port_tilt_deg)},
                          {"leds", leds}};
  return QJsonObject{{"format", "docksight-error-budget-draw"},
                     {"version", 1},
                     {"source", QString::fromStdString(budget_source)},
                     {"world_seed", worldSeedJson(world_seed)},
                     {"budget", errorBudgetToJson(budget)},
                     {"drawn", drawn}};
}

}  // namespace docksight::core
