#pragma once
// Hands the runner's newest result to the views at most at the screen rate. The runner's
// resultAvailable() is already coalesced; this adds the rate limit (a 100 fps pipeline must not
// repaint at 100 fps) and counts how often the views were refreshed.
#include <cstdint>
#include <deque>
#include <memory>

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include "docksight/frame_result.hpp"
#include "docksight/pipeline/pipeline_runner.hpp"

namespace docksight::ui {

class ResultDispatcher final : public QObject {
  Q_OBJECT

 public:
  explicit ResultDispatcher(QObject* parent = nullptr);

  // Follows this runner (nullptr: none). The runner must outlive the connection or be reset.
  void setRunner(core::PipelineRunner* runner);
  // Upper bound on dispatches per second; <= 0 means the primary screen's refresh rate.
  void setMaximumRate(double rate_hz);
  double maximumRate() const { return maximum_rate_hz_; }

  // Dispatches per second over the last two seconds of wall time.
  double dispatchRate() const;
  std::uint64_t dispatched() const { return dispatched_; }

 Q_SIGNALS:
  void resultReady(std::shared_ptr<const docksight::core::FrameResult> result);

 private:
  void onResultAvailable();
  void dispatch();

  QPointer<core::PipelineRunner> runner_;
  QMetaObject::Connection connection_;
  QTimer pending_;
  QElapsedTimer clock_;
  double maximum_rate_hz_ = 60.0;
  qint64 last_dispatch_ms_ = -1'000'000;
  std::shared_ptr<const core::FrameResult> last_source_;  // the runner's result last dispatched
  std::uint64_t event_cursor_ = 0;                        // PipelineRunner::eventsSince
  std::uint64_t dispatched_ = 0;
  std::deque<qint64> recent_ms_;
};

}  // namespace docksight::ui
