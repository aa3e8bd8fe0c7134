#pragma once
// The tracker dock: the state, large and coloured; a strip of the state over the last minute;
// the LEDs tracked and identified; range, bearing, elevation, roll, pitch and yaw of the best
// pose (or the homing direction); the pose's quality; and a timeline of the transitions and
// warnings with their reasons (FrameResult::events), newest first. Above the state, an alarm
// banner (red, with the reasons) shows the conditions an operator must not miss until they
// clear or are acknowledged (AlarmConditions).
#include <map>
#include <memory>
#include <optional>

#include <QWidget>

#include "docksight/frame_result.hpp"
#include "docksight/ui/session/alarm_conditions.hpp"
#include "docksight/uuv_model.hpp"

class QGridLayout;
class QLabel;
class QListWidget;
class QPushButton;

namespace docksight::ui {

class StateTimeline;

class TrackerPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit TrackerPanel(QWidget* parent = nullptr);

  void setModel(const core::UuvModel& uuv);
  void showResult(const core::FrameResult& result);
  // A warning that came with no frame (the source failed or timed out), at the last frame's
  // time, in red.
  void showWarning(const QString& text);
  void clearHistory();
  // The alarm banner: hidden when `alarms` is empty.
  void showAlarms(const std::vector<Alarm>& alarms);
  bool alarmShown() const;
  QString alarmText() const;

  // The text a value shows, by key: state, leds, detections, range, bearing, elevation, roll,
  // pitch, yaw, source, quality. For tests and tooltips.
  QString valueText(const QString& key) const;
  QStringList events() const;

 Q_SIGNALS:
  // The operator pressed Acknowledge on the banner.
  void alarmsAcknowledged();

 private:
  QLabel* addValue(QGridLayout* grid, int row, int column, const QString& key, const QString& title);
  void addEvent(double time_s, const QString& text, const QColor& colour);

  QWidget* banner_ = nullptr;
  QLabel* banner_text_ = nullptr;
  QPushButton* acknowledge_ = nullptr;
  QLabel* state_ = nullptr;
  StateTimeline* timeline_ = nullptr;
  QListWidget* events_ = nullptr;
  std::map<QString, QLabel*> values_;
  std::size_t led_count_ = 0;
  std::optional<core::TrackerState> last_state_;
  double last_time_s_ = 0.0;
  int max_events_ = 500;
};

}  // namespace docksight::ui
