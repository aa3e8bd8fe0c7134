#pragma once
// The barge ground-truth matrix (report section 5.2, ALGORITHMS section 10): five ranges, two
// depths, UUV yaw from nose-on to 85 deg off, up to ten horizontal image positions (camera yaw)
// and two vertical offsets (level, and the UUV about 10 deg above the camera as in Figures
// D.2-D.12), with the 5.4 deg roll mounting offset; several frames per pose.
#include <vector>

#include "docksight/simulator/scenario.hpp"

namespace docksight::core::simulator {

inline constexpr double kBargeRanges_m[] = {2.0, 5.0, 8.0, 11.0, 13.0};
inline constexpr double kBargeDepths_m[] = {20.0, 5.0};
// Elevation offsets used at each range in Annex D (m above the camera's horizontal plane).
inline constexpr double kBargeVerticalOffsets_m[] = {0.2, 0.9, 1.4, 2.0, 2.2};
inline constexpr double kBargeYawOffNoseOn_deg[] = {0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 85.0};
// Horizontal positions span the field, leaving room for the hull: half field in water.
inline constexpr double kBargeHalfField_deg = 20.0;
inline constexpr double kBargeFieldMargin_deg = 3.0;

class BargeScenario final : public Scenario {
 public:
  explicit BargeScenario(const ScenarioOptions& options);
  std::string name() const override { return "barge"; }
  std::optional<ScenarioSample> sample(std::size_t frame_index) const override;
  std::size_t frameCount() const override { return frames_; }
  bool holdsPoses() const override { return true; }
  std::optional<ScenarioSample> operatorReference(std::size_t frame_index) const override;
  std::size_t poseCount() const { return poses_.size(); }

 private:
  struct PoseEntry final {
    Pose pose;
    double depth_m = 20.0;
    double range_m = 0.0;  // the setting's range (the pose's before the offsets)
  };
  ScenarioOptions options_;
  SceneConditions base_;
  std::vector<PoseEntry> poses_;
  std::size_t frames_ = 0;
};

}  // namespace docksight::core::simulator
