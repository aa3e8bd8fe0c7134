#pragma once
// One pose held for many frames (report Figure 35: 11 m range, 20 m depth, the UUV static): the
// noise study.
#include "docksight/simulator/scenario.hpp"

namespace docksight::core::simulator {

inline constexpr double kStaticRange_m = 11.0;
inline constexpr std::size_t kStaticFrames = 100;

class StaticScenario final : public Scenario {
 public:
  explicit StaticScenario(const ScenarioOptions& options);
  std::string name() const override { return "static"; }
  std::optional<ScenarioSample> sample(std::size_t frame_index) const override;
  std::size_t frameCount() const override { return frames_; }
  bool holdsPoses() const override { return true; }
  // The one pose is the operator's view.
  std::optional<ScenarioSample> operatorReference(std::size_t frame_index) const override { return sample(frame_index); }

 private:
  ScenarioOptions options_;
  ScenarioSample held_;
  std::size_t frames_ = kStaticFrames;
};

}  // namespace docksight::core::simulator
