#pragma once
// A strip of the tracker's state over the last minute of frame time, one colour per state, so
// an operator sees at a glance how often tracking dropped out.
#include <cstdint>
#include <deque>

#include <QColor>
#include <QWidget>

#include "docksight/tracker_state.hpp"

namespace docksight::ui {

// The state colours used across the console.
QColor colourForState(core::TrackerState state);

class StateTimeline final : public QWidget {
  Q_OBJECT

 public:
  explicit StateTimeline(QWidget* parent = nullptr);

  void addSample(double time_s, core::TrackerState state);
  void clear();
  void setWindow(double window_s);
  std::size_t sampleCount() const { return samples_.size(); }

  QSize sizeHint() const override { return {300, 18}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct Sample {
    double time_s;
    core::TrackerState state;
  };
  std::deque<Sample> samples_;
  double window_s_ = 60.0;
};

}  // namespace docksight::ui
