#include "filter_stage.hpp"

namespace docksight::core {

std::optional<PoseEstimate> FilterStage::filter(std::int64_t timestamp_ns,
                                                const std::optional<PoseSolution>& measurement, StageLog& log) {
  if (!filter_) return std::nullopt;
  auto timer = log.time("filter");
  return filter_.instance->update(timestamp_ns, measurement);
}

void FilterStage::reset() {
  if (filter_) filter_.instance->reset();
}

}  // namespace docksight::core
