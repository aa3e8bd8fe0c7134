#pragma once
// Where a stage reports what the frame's result should say besides its output: events (warnings,
// failures with reasons) and how long it took, under the stage's name.
#include <chrono>
#include <string>
#include <vector>

#include "docksight/frame_result.hpp"

namespace docksight::core {

class StageLog final {
 public:
  explicit StageLog(FrameResult& result) : events_(result.events), timings_(result.timings) {}

  void event(std::string message) { events_.push_back(std::move(message)); }

  // Times the enclosing scope as `stage` ("detect.<id>", "fusion", "track", "identify", "solve",
  // "filter").
  class Timer final {
   public:
    Timer(StageLog& log, std::string stage)
        : log_(log), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
    ~Timer() {
      const auto elapsed = std::chrono::steady_clock::now() - start_;
      log_.timings_.push_back({stage_, std::chrono::duration<double, std::micro>(elapsed).count()});
    }
    Timer(const Timer&) = delete;
    Timer& operator=(const Timer&) = delete;

   private:
    StageLog& log_;
    std::string stage_;
    std::chrono::steady_clock::time_point start_;
  };

  Timer time(std::string stage) { return Timer(*this, std::move(stage)); }

 private:
  std::vector<std::string>& events_;
  std::vector<StageTiming>& timings_;
};

}  // namespace docksight::core
