#include "state_timeline.hpp"

#include <algorithm>
#include <cmath>

#include <QPainter>

namespace docksight::ui {

QColor colourForState(core::TrackerState state) {
  switch (state) {
    case core::TrackerState::Initializing: return {70, 120, 200};
    case core::TrackerState::Acquiring: return {230, 160, 30};
    case core::TrackerState::Tracking: return {40, 170, 70};
    case core::TrackerState::Lost: return {210, 50, 50};
  }
  return {128, 128, 128};
}

StateTimeline::StateTimeline(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("stateTimeline"));
  setMinimumHeight(14);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setToolTip(tr("Tracker state over the last minute: blue initializing, orange acquiring, green tracking, red lost"));
}

void StateTimeline::addSample(double time_s, core::TrackerState state) {
  if (!std::isfinite(time_s)) return;
  if (!samples_.empty() && time_s < samples_.back().time_s) samples_.clear();  // the source restarted
  samples_.push_back({time_s, state});
  while (samples_.size() > 1 && samples_.back().time_s - samples_.front().time_s > window_s_) samples_.pop_front();
  update();
}

void StateTimeline::clear() {
  samples_.clear();
  update();
}

void StateTimeline::setWindow(double window_s) {
  if (std::isfinite(window_s) && window_s > 0.0) window_s_ = window_s;
  update();
}

void StateTimeline::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(40, 40, 44));
  if (samples_.empty()) return;
  const double end_s = samples_.back().time_s;
  const double start_s = end_s - window_s_;
  const auto xFor = [&](double t) { return (t - start_s) / window_s_ * width(); };
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const double t0 = samples_[i].time_s;
    const double t1 = i + 1 < samples_.size() ? samples_[i + 1].time_s : end_s;
    const double x0 = xFor(t0);
    const double x1 = std::max(xFor(t1), x0 + 1.0);
    painter.fillRect(QRectF(x0, 0.0, x1 - x0, height()), colourForState(samples_[i].state));
  }
}

}  // namespace docksight::ui
