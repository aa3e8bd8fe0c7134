#pragma once
// The simulated UUV flown by an operator: its pose in the camera frame and the rates the
// operator commands, integrated over time steps. The simulator's `manual` scenario advances it
// by one frame period per frame, so a run depends on frame timestamps only (reproducible).
//
//   ManualPilot pilot(ManualPilotLimits{}, 8.0);   // 8 m out on the optical axis, nose-on
//   pilot.setRates({.surge_mps = 0.5});             // towards the camera
//   pilot.advance(0.1);                             // xi is now 7.95 m
//
// Conventions (pose.hpp): camera axes xi (optical axis), mu (right), nu (down); body axes x
// forward, y starboard, z down; A = Rz(psi) Ry(theta) Rx(phi). Nose-on is yaw 180 deg: body x
// points along -xi, towards the camera, as in the docking scenario.
#include <optional>
#include <string>

#include "docksight/pose.hpp"

namespace docksight::core {

// What the operator commands, in the UUV's own axes.
struct PilotRates final {
  double surge_mps = 0.0;     // along body x (the nose)
  double sway_mps = 0.0;      // along body y (starboard)
  double heave_mps = 0.0;     // along body z (down)
  double yaw_rate_dps = 0.0;  // about body z

  bool operator==(const PilotRates&) const = default;
};

struct ManualPilotLimits final {
  // The UUV stops here: its nose LED (0.75 m ahead of the Iver2's body origin) is then 0.25 m
  // in front of the lens. Motion towards the camera below it is cancelled, never reflected.
  double contact_range_m = 1.0;
  double max_range_m = 200.0;            // the simulator's farthest scenario range
  // |mu| and |nu| at most this fraction of xi: the UUV stays within +-45 deg of the optical
  // axis, where the camera can still see it, instead of drifting out of the world.
  double max_off_axis_ratio = 1.0;
};

class ManualPilot final {
 public:
  explicit ManualPilot(ManualPilotLimits limits = {}, double start_range_m = 8.0);

  // Empty when the limits and the start range are usable, else the reason.
  static std::optional<std::string> problemOf(const ManualPilotLimits& limits, double start_range_m);

  // Back to the start pose: on the optical axis at `start_range_m` (clamped to the limits),
  // nose-on, level; rates and drift are kept.
  void restart(double start_range_m);
  void setRates(const PilotRates& rates) { rates_ = rates; }
  const PilotRates& rates() const { return rates_; }
  // A water current carrying the UUV across the view (camera mu, m/s, + to the right).
  void setCurrentDrift(double drift_mps) { current_drift_mps_ = drift_mps; }
  double currentDrift() const { return current_drift_mps_; }

  // Moves the UUV by its rates and the current for `dt_s` seconds (non-positive or non-finite
  // steps do nothing), then applies the limits.
  void advance(double dt_s);

  const Pose& pose() const { return pose_; }
  double startRange() const { return start_range_m_; }
  const ManualPilotLimits& limits() const { return limits_; }
  // True while the UUV rests at the contact range.
  bool atContact() const { return at_contact_; }

 private:
  void clampToLimits();

  ManualPilotLimits limits_;
  double start_range_m_ = 8.0;
  PilotRates rates_;
  double current_drift_mps_ = 0.0;
  Pose pose_;
  bool at_contact_ = false;
};

// Yaw of a UUV pointing straight at the camera along the optical axis (180 deg).
double noseOnYaw_rad();

}  // namespace docksight::core
