#include "output_stage.hpp"

namespace docksight::core {

Status OutputStage::open() {
  if (open_) return Status::ok();
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    if (auto s = outputs_[i].instance->open(); !s) {
      for (std::size_t j = 0; j < i; ++j) outputs_[j].instance->close();
      return Status::error("output '" + outputs_[i].id + "': " + s.message());
    }
  }
  open_ = true;
  return Status::ok();
}

void OutputStage::close() {
  if (!open_) return;
  for (auto& output : outputs_) output.instance->close();
  open_ = false;
}

void OutputStage::publish(const FrameResult& result, StageLog& log) {
  if (outputs_.empty() || !open_) return;
  auto timer = log.time("output");
  for (auto& output : outputs_) output.instance->publish(result);
}

}  // namespace docksight::core
