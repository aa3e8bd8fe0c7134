#include "docksight/io/replay_difference.hpp"

#include <algorithm>
#include <cmath>

#include "docksight/units.hpp"

namespace docksight::core {

namespace {

double wrappedDeg(double a_rad, double b_rad) {
  const double difference_deg = std::fabs(std::remainder(radToDeg(a_rad - b_rad), 360.0));
  return std::min(difference_deg, 180.0);
}

}  // namespace

double attitudeDifferenceDeg(const Pose& a, const Pose& b) {
  return std::max({wrappedDeg(a.roll_rad, b.roll_rad), wrappedDeg(a.pitch_rad, b.pitch_rad),
                   wrappedDeg(a.yaw_rad, b.yaw_rad)});
}

FrameDifference ReplayDifference::add(std::uint64_t frame, const std::string& new_state,
                                      const std::optional<Pose>& new_pose, const RecordedFrameResult& recorded) {
  FrameDifference difference;
  difference.frame = frame;
  difference.new_state = new_state;
  difference.recorded_state = recorded.state;
  difference.state_agrees = new_state == recorded.state;
  difference.pose_presence_agrees = new_pose.has_value() == recorded.pose.has_value();
  ++run_.frames_compared;
  if (!difference.state_agrees) ++run_.state_disagreements;
  if (!difference.pose_presence_agrees) ++run_.pose_presence_disagreements;
  if (new_pose && recorded.pose) {
    difference.position_m = (new_pose->position_m - recorded.pose->position_m).norm();
    difference.attitude_deg = attitudeDifferenceDeg(*new_pose, *recorded.pose);
    ++run_.frames_with_both_poses;
    if (*difference.position_m > run_.max_position_m || run_.frames_with_both_poses == 1) {
      run_.max_position_m = *difference.position_m;
      run_.max_position_frame = frame;
    }
    run_.max_attitude_deg = std::max(run_.max_attitude_deg, *difference.attitude_deg);
  }
  last_ = difference;
  return difference;
}

void ReplayDifference::reset() {
  run_ = {};
  last_.reset();
}

}  // namespace docksight::core
