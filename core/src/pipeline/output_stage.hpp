#pragma once
// Output: every frame's result handed to each configured output (a UDP sender, ...), after the
// filter. Outputs never block; their cost is timed as "output".
#include <vector>

#include "docksight/pipeline/pipeline.hpp"
#include "stage_log.hpp"

namespace docksight::core {

class OutputStage final {
 public:
  explicit OutputStage(std::vector<PluginSlot<PoseOutput>>& outputs) : outputs_(outputs) {}

  // Opens each output; the first that cannot open is the error, naming it, and those opened
  // before it are closed again.
  Status open();
  void close();
  // Nothing happens (and nothing is timed) without outputs.
  void publish(const FrameResult& result, StageLog& log);

 private:
  std::vector<PluginSlot<PoseOutput>>& outputs_;
  bool open_ = false;
};

}  // namespace docksight::core
