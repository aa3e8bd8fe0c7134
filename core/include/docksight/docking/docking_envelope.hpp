#pragma once
// The docking envelope: the capture window, relative to the camera, inside which a dock could
// take the UUV, and the dwell tracker that says how long the UUV has been inside and whether
// it docked. Its parameters are declared once, in dockingEnvelopeParameterBinder(); the
// console's indicator, the run summary and the tests all take their defaults from there.
//
//   const DockingEnvelope envelope(dockingEnvelopeParameterBinder().defaults());
//   EnvelopeCheck check = envelope.check(pose);     // check.inside, else check.reason
//   DockingDwell dwell(envelope.settings());
//   dwell.update(frame.timestamp_ns, pose);         // every frame, in time order
//   if (dwell.docked()) ...                         // inside, close, for the hold time
#include <cstdint>
#include <optional>
#include <string>

#include "docksight/parameter_binding.hpp"
#include "docksight/pose.hpp"

namespace docksight::core {

// Owner name of the envelope's parameters where a configuration or a panel needs one.
inline constexpr const char* kDockingEnvelopeOwner = "docking_envelope";

// Defaults suit the 5-LED Iver2 (1.5 m long, nose LED 0.75 m ahead of the body origin) and
// the simulator's contact range of 1 m. All limits are on the body origin's pose in camera axes.
struct DockingEnvelopeSettings final {
  double min_range_m{};       // xi window along the optical axis
  double max_range_m{};
  double max_lateral_m{};     // |mu|
  double max_vertical_m{};    // |nu|
  double max_roll_deg{};      // |phi|
  double max_pitch_deg{};     // |theta|
  double max_yaw_error_deg{}; // |psi - 180 deg|: heading off nose-on (parallel to the optical axis)
  double dock_range_m{};      // docked: inside the envelope at xi <= this ...
  double dock_hold_s{};       // ... continuously for at least this long
};

const ParameterBinder<DockingEnvelopeSettings>& dockingEnvelopeParameterBinder();

// Which limit a pose breaks (the first in this order), or None.
enum class EnvelopeLimit { None = 0, NotFinite, RangeTooClose, RangeTooFar, Lateral, Vertical, Roll, Pitch, YawError };
std::string toString(EnvelopeLimit limit);

struct EnvelopeCheck final {
  bool inside = false;
  EnvelopeLimit limit = EnvelopeLimit::NotFinite;
  std::string reason;  // empty inside; else e.g. "lateral offset 0.42 m > 0.30 m"
};

class DockingEnvelope final {
 public:
  explicit DockingEnvelope(DockingEnvelopeSettings settings);
  EnvelopeCheck check(const Pose& pose) const;
  bool contains(const Pose& pose) const { return check(pose).inside; }
  // Inside and at or within the dock range.
  bool closeEnoughToDock(const Pose& pose) const;
  const DockingEnvelopeSettings& settings() const { return settings_; }

 private:
  DockingEnvelopeSettings settings_;
};

// Time inside the envelope over a run, fed one pose (or none) per frame in time order. The time
// from one sample to the next counts as inside when the earlier sample was inside; a sample
// with no pose counts as outside. A timestamp that goes backwards starts the streaks again
// (a looping source) but keeps the totals.
class DockingDwell final {
 public:
  explicit DockingDwell(DockingEnvelopeSettings settings);

  void update(std::int64_t timestamp_ns, const std::optional<Pose>& pose);
  void reset();

  const EnvelopeCheck& last() const { return last_; }
  bool inside() const { return last_.inside; }
  double insideContinuously_s() const;  // since the current streak began; 0 outside
  double insideTotal_s() const { return total_inside_ns_ * 1e-9; }
  // Latched: once the hold time was met at the dock range, the run counts as docked.
  bool docked() const { return docked_at_ns_.has_value(); }
  std::optional<std::int64_t> dockedAt_ns() const { return docked_at_ns_; }

 private:
  DockingEnvelope envelope_;
  EnvelopeCheck last_;
  std::optional<std::int64_t> previous_ns_;
  std::optional<std::int64_t> streak_start_ns_;
  std::optional<std::int64_t> close_streak_start_ns_;
  std::int64_t now_ns_ = 0;
  double total_inside_ns_ = 0.0;
  std::optional<std::int64_t> docked_at_ns_;
};

}  // namespace docksight::core
