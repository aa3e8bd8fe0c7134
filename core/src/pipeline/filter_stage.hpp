#pragma once
// Filter: the pose smoothed over time, predicted through frames without a measurement.
#include <cstdint>
#include <optional>

#include "docksight/pipeline/pipeline.hpp"
#include "docksight/pose_solution.hpp"
#include "stage_log.hpp"

namespace docksight::core {

class FilterStage final {
 public:
  explicit FilterStage(PluginSlot<PoseFilter>& filter) : filter_(filter) {}

  // Empty without a filter. Timed as "filter".
  std::optional<PoseEstimate> filter(std::int64_t timestamp_ns, const std::optional<PoseSolution>& measurement,
                                     StageLog& log);
  void reset();

 private:
  PluginSlot<PoseFilter>& filter_;
};

}  // namespace docksight::core
