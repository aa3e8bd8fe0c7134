#pragma once
// How a replay's new results differ from the recorded ones, frame by frame and over the run:
// the console's difference readout. For one frame: the position difference (m), the largest
// roll/pitch/yaw difference (deg, wrapped to +-180) and whether the tracker states agree. Over
// the run: frames compared (both had a row), frames where both had a pose, the largest position
// and attitude differences, state disagreements.
#include <cstdint>
#include <optional>
#include <string>

#include "docksight/io/recorded_results.hpp"
#include "docksight/pose.hpp"

namespace docksight::core {

struct FrameDifference final {
  std::uint64_t frame = 0;
  std::optional<double> position_m;    // both poses present
  std::optional<double> attitude_deg;  // both poses present
  bool pose_presence_agrees = true;    // both have a pose, or neither
  bool state_agrees = true;
  std::string new_state;
  std::string recorded_state;
};

struct RunDifference final {
  std::uint64_t frames_compared = 0;
  std::uint64_t frames_with_both_poses = 0;
  std::uint64_t pose_presence_disagreements = 0;
  std::uint64_t state_disagreements = 0;
  double max_position_m = 0.0;
  std::uint64_t max_position_frame = 0;
  double max_attitude_deg = 0.0;
};

// The larger of the three angle differences, each wrapped into [0, 180] deg.
double attitudeDifferenceDeg(const Pose& a, const Pose& b);

class ReplayDifference final {
 public:
  // Compares the new result of `frame` with its recorded row and adds it to the run.
  FrameDifference add(std::uint64_t frame, const std::string& new_state, const std::optional<Pose>& new_pose,
                      const RecordedFrameResult& recorded);
  void reset();
  const RunDifference& run() const { return run_; }
  const std::optional<FrameDifference>& last() const { return last_; }

 private:
  RunDifference run_;
  std::optional<FrameDifference> last_;
};

}  // namespace docksight::core
