#pragma once
// The health line: frames per second acquired and processed, frames dropped (replaced before
// processing reached them) and acquisition errors, grab-to-result latency, each stage's time,
// and how often the views were refreshed. On the left, an alarm message that flashes (red and
// white) while an operator alarm is shown.
#include <QTimer>
#include <QWidget>

#include "docksight/pipeline/pipeline_runner.hpp"

class QLabel;

namespace docksight::ui {

class HealthBar final : public QWidget {
  Q_OBJECT

 public:
  explicit HealthBar(QWidget* parent = nullptr);

  void showCounters(const core::RunnerCounters& counters, double view_fps);
  QString text() const;
  // Flashes `message`; an empty message hides it.
  void showAlarm(const QString& message);
  QString alarmText() const;

 private:
  void flash();

  QLabel* alarm_ = nullptr;
  QTimer flash_timer_;
  bool flash_on_ = false;
  QLabel* rates_ = nullptr;
  QLabel* stages_ = nullptr;
  std::uint64_t last_dropped_ = 0;
};

}  // namespace docksight::ui
