#include "docksight/ui/session/result_dispatcher.hpp"

#include <algorithm>
#include <cmath>

#include <QGuiApplication>
#include <QScreen>

namespace docksight::ui {

ResultDispatcher::ResultDispatcher(QObject* parent) : QObject(parent) {
  clock_.start();
  pending_.setSingleShot(true);
  connect(&pending_, &QTimer::timeout, this, &ResultDispatcher::dispatch);
  setMaximumRate(0.0);
}

void ResultDispatcher::setRunner(core::PipelineRunner* runner) {
  if (connection_) disconnect(connection_);
  pending_.stop();
  runner_ = runner;
  last_source_.reset();
  event_cursor_ = 0;
  if (runner != nullptr)
    connection_ = connect(runner, &core::PipelineRunner::resultAvailable, this, &ResultDispatcher::onResultAvailable,
                          Qt::QueuedConnection);
}

void ResultDispatcher::setMaximumRate(double rate_hz) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    const QScreen* screen = QGuiApplication::primaryScreen();
    rate_hz = screen != nullptr && screen->refreshRate() > 1.0 ? screen->refreshRate() : 60.0;
  }
  maximum_rate_hz_ = std::clamp(rate_hz, 1.0, 240.0);
}

double ResultDispatcher::dispatchRate() const {
  const qint64 now = clock_.elapsed();
  const auto recent = std::count_if(recent_ms_.begin(), recent_ms_.end(), [now](qint64 t) { return now - t <= 2000; });
  return static_cast<double>(recent) / 2.0;
}

void ResultDispatcher::onResultAvailable() {
  if (pending_.isActive()) return;  // a dispatch is already scheduled; it will read the newest
  const double interval_ms = 1000.0 / maximum_rate_hz_;
  const double since_ms = static_cast<double>(clock_.elapsed() - last_dispatch_ms_);
  if (since_ms >= interval_ms) {
    dispatch();
  } else {
    pending_.start(static_cast<int>(std::ceil(interval_ms - since_ms)));
  }
}

void ResultDispatcher::dispatch() {
  if (!runner_) return;
  auto result = runner_->latestResult();
  if (!result) return;
  if (result == last_source_) return;  // nothing new since the last dispatch
  last_source_ = result;
  // Frames this view skipped may hold transitions and warnings: hand them on with the newest
  // result (a copy sharing the frame's pixels) so that no reason is lost.
  // The runner's events since the last dispatch end with this result's own; any more came with
  // results skipped here. (Not told apart by sequence: results without a frame carry the last
  // frame's sequence.)
  const std::vector<core::RunnerEvent> events = runner_->eventsSince(event_cursor_);
  if (events.size() != result->events.size()) {
    auto merged = std::make_shared<core::FrameResult>(*result);
    merged->events.clear();
    for (const auto& event : events) merged->events.push_back(event.text);
    result = std::move(merged);
  }
  last_dispatch_ms_ = clock_.elapsed();
  ++dispatched_;
  recent_ms_.push_back(last_dispatch_ms_);
  while (!recent_ms_.empty() && last_dispatch_ms_ - recent_ms_.front() > 2000) recent_ms_.pop_front();
  Q_EMIT resultReady(std::move(result));
}

}  // namespace docksight::ui
