#include "docksight/docking/docking_envelope.hpp"

#include <cmath>
#include <cstdio>

#include "docksight/simulator/manual_pilot.hpp"
#include "docksight/units.hpp"

namespace docksight::core {

const ParameterBinder<DockingEnvelopeSettings>& dockingEnvelopeParameterBinder() {
  using S = DockingEnvelopeSettings;
  using Declare = ParameterDeclarations<S>;
  static const ParameterBinder<S> binder({
      Declare::real("min_range_m", &S::min_range_m, 1.0, 0.0, 200.0, "m",
                    "capture window: nearest range along the optical axis (the simulator's contact range)"),
      Declare::real("max_range_m", &S::max_range_m, 4.0, 0.0, 200.0, "m",
                    "capture window: farthest range along the optical axis"),
      Declare::real("max_lateral_m", &S::max_lateral_m, 0.25, 0.0, 50.0, "m",
                    "capture window: largest sideways offset |mu| from the optical axis"),
      Declare::real("max_vertical_m", &S::max_vertical_m, 0.25, 0.0, 50.0, "m",
                    "capture window: largest vertical offset |nu| from the optical axis"),
      Declare::real("max_roll_deg", &S::max_roll_deg, 15.0, 0.0, 180.0, "deg", "capture window: largest |roll|"),
      Declare::real("max_pitch_deg", &S::max_pitch_deg, 10.0, 0.0, 90.0, "deg", "capture window: largest |pitch|"),
      Declare::real("max_yaw_error_deg", &S::max_yaw_error_deg, 10.0, 0.0, 180.0, "deg",
                    "capture window: largest heading error from nose-on (yaw 180 deg, parallel to the optical axis)"),
      Declare::real("dock_range_m", &S::dock_range_m, 1.5, 0.0, 200.0, "m",
                    "docked: inside the window at or within this range ..."),
      Declare::real("dock_hold_s", &S::dock_hold_s, 2.0, 0.0, 3600.0, "s", "... continuously for this long"),
  });
  return binder;
}

std::string toString(EnvelopeLimit limit) {
  switch (limit) {
    case EnvelopeLimit::None: return "none";
    case EnvelopeLimit::NotFinite: return "no pose";
    case EnvelopeLimit::RangeTooClose: return "too close";
    case EnvelopeLimit::RangeTooFar: return "too far";
    case EnvelopeLimit::Lateral: return "lateral";
    case EnvelopeLimit::Vertical: return "vertical";
    case EnvelopeLimit::Roll: return "roll";
    case EnvelopeLimit::Pitch: return "pitch";
    case EnvelopeLimit::YawError: return "yaw";
  }
  return "unknown";
}

namespace {

std::string beyond(const char* what, double value, const char* relation, double limit, const char* unit) {
  char text[160];
  std::snprintf(text, sizeof text, "%s %.2f %s %s %.2f %s", what, value, unit, relation, limit, unit);
  return text;
}

}  // namespace

DockingEnvelope::DockingEnvelope(DockingEnvelopeSettings settings) : settings_(settings) {}

EnvelopeCheck DockingEnvelope::check(const Pose& pose) const {
  EnvelopeCheck result;
  const auto outside = [&](EnvelopeLimit limit, std::string reason) {
    result.inside = false;
    result.limit = limit;
    result.reason = std::move(reason);
    return result;
  };
  if (!pose.isFinite()) return outside(EnvelopeLimit::NotFinite, "no pose");
  const Eigen::Vector3d& p = pose.position_m;
  const DockingEnvelopeSettings& s = settings_;
  if (p.x() < s.min_range_m) return outside(EnvelopeLimit::RangeTooClose, beyond("range", p.x(), "<", s.min_range_m, "m"));
  if (p.x() > s.max_range_m) return outside(EnvelopeLimit::RangeTooFar, beyond("range", p.x(), ">", s.max_range_m, "m"));
  if (std::abs(p.y()) > s.max_lateral_m)
    return outside(EnvelopeLimit::Lateral, beyond("lateral offset", std::abs(p.y()), ">", s.max_lateral_m, "m"));
  if (std::abs(p.z()) > s.max_vertical_m)
    return outside(EnvelopeLimit::Vertical, beyond("vertical offset", std::abs(p.z()), ">", s.max_vertical_m, "m"));
  const double roll_deg = std::abs(radToDeg(wrapAngle(pose.roll_rad)));
  if (roll_deg > s.max_roll_deg) return outside(EnvelopeLimit::Roll, beyond("roll", roll_deg, ">", s.max_roll_deg, "deg"));
  const double pitch_deg = std::abs(radToDeg(wrapAngle(pose.pitch_rad)));
  if (pitch_deg > s.max_pitch_deg)
    return outside(EnvelopeLimit::Pitch, beyond("pitch", pitch_deg, ">", s.max_pitch_deg, "deg"));
  const double yaw_error_deg = std::abs(radToDeg(wrapAngle(pose.yaw_rad - noseOnYaw_rad())));
  if (yaw_error_deg > s.max_yaw_error_deg)
    return outside(EnvelopeLimit::YawError, beyond("yaw error", yaw_error_deg, ">", s.max_yaw_error_deg, "deg"));
  result.inside = true;
  result.limit = EnvelopeLimit::None;
  return result;
}

bool DockingEnvelope::closeEnoughToDock(const Pose& pose) const {
  return contains(pose) && pose.position_m.x() <= settings_.dock_range_m;
}

DockingDwell::DockingDwell(DockingEnvelopeSettings settings) : envelope_(settings) { reset(); }

void DockingDwell::reset() {
  last_ = EnvelopeCheck{};
  last_.reason = "no pose";
  previous_ns_.reset();
  streak_start_ns_.reset();
  close_streak_start_ns_.reset();
  now_ns_ = 0;
  total_inside_ns_ = 0.0;
  docked_at_ns_.reset();
}

void DockingDwell::update(std::int64_t timestamp_ns, const std::optional<Pose>& pose) {
  if (previous_ns_ && timestamp_ns < *previous_ns_) {
    streak_start_ns_.reset();
    close_streak_start_ns_.reset();
  } else if (previous_ns_ && last_.inside) {
    total_inside_ns_ += static_cast<double>(timestamp_ns - *previous_ns_);
  }
  previous_ns_ = timestamp_ns;
  now_ns_ = timestamp_ns;
  if (pose) {
    last_ = envelope_.check(*pose);
  } else {
    last_ = EnvelopeCheck{};
    last_.reason = "no pose";
  }
  if (!last_.inside) {
    streak_start_ns_.reset();
    close_streak_start_ns_.reset();
    return;
  }
  if (!streak_start_ns_) streak_start_ns_ = timestamp_ns;
  if (pose->position_m.x() > envelope_.settings().dock_range_m) {
    close_streak_start_ns_.reset();
    return;
  }
  if (!close_streak_start_ns_) close_streak_start_ns_ = timestamp_ns;
  const double held_s = static_cast<double>(timestamp_ns - *close_streak_start_ns_) * 1e-9;
  // A nanosecond of rounding in the timestamps must not cost a frame of hold time.
  if (!docked_at_ns_ && held_s + 1e-6 >= envelope_.settings().dock_hold_s) docked_at_ns_ = timestamp_ns;
}

double DockingDwell::insideContinuously_s() const {
  if (!last_.inside || !streak_start_ns_) return 0.0;
  return static_cast<double>(now_ns_ - *streak_start_ns_) * 1e-9;
}

}  // namespace docksight::core
