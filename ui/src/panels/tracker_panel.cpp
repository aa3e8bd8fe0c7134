#include "docksight/ui/panels/tracker_panel.hpp"

#include <QGridLayout>
#include <QLabel>
#include <QHBoxLayout>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "docksight/units.hpp"
#include "state_timeline.hpp"

namespace docksight::ui {

namespace {

QString degrees(double radians) { return QStringLiteral("%1°").arg(core::radToDeg(radians), 0, 'f', 2); }

}  // namespace

TrackerPanel::TrackerPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("trackerPanel"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  banner_ = new QWidget(this);
  banner_->setObjectName(QStringLiteral("trackerAlarm"));
  banner_->setAutoFillBackground(true);
  QPalette banner_palette = banner_->palette();
  banner_palette.setColor(QPalette::Window, QColor(200, 30, 30));
  banner_palette.setColor(QPalette::WindowText, Qt::white);
  banner_->setPalette(banner_palette);
  auto* banner_layout = new QHBoxLayout(banner_);
  banner_layout->setContentsMargins(8, 4, 4, 4);
  banner_text_ = new QLabel(banner_);
  banner_text_->setObjectName(QStringLiteral("trackerAlarmText"));
  banner_text_->setWordWrap(true);
  QFont banner_font = banner_text_->font();
  banner_font.setBold(true);
  banner_text_->setFont(banner_font);
  acknowledge_ = new QPushButton(tr("Acknowledge"), banner_);
  acknowledge_->setObjectName(QStringLiteral("trackerAlarmAcknowledge"));
  connect(acknowledge_, &QPushButton::clicked, this, &TrackerPanel::alarmsAcknowledged);
  banner_layout->addWidget(banner_text_, 1);
  banner_layout->addWidget(acknowledge_);
  banner_->hide();
  layout->addWidget(banner_);
  state_ = new QLabel(tr("—"), this);
  state_->setObjectName(QStringLiteral("trackerState"));
  state_->setAlignment(Qt::AlignCenter);
  QFont font = state_->font();
  font.setPointSizeF(font.pointSizeF() * 2.2);
  font.setBold(true);
  state_->setFont(font);
  state_->setMinimumHeight(48);
  state_->setAutoFillBackground(true);
  layout->addWidget(state_);
  timeline_ = new StateTimeline(this);
  layout->addWidget(timeline_);

  auto* grid = new QGridLayout();
  grid->setHorizontalSpacing(12);
  addValue(grid, 0, 0, QStringLiteral("leds"), tr("LEDs tracked / identified"));
  addValue(grid, 0, 2, QStringLiteral("detections"), tr("Detections"));
  addValue(grid, 1, 0, QStringLiteral("range"), tr("Range"));
  addValue(grid, 1, 2, QStringLiteral("roll"), tr("Roll"));
  addValue(grid, 2, 0, QStringLiteral("bearing"), tr("Bearing"));
  addValue(grid, 2, 2, QStringLiteral("pitch"), tr("Pitch"));
  addValue(grid, 3, 0, QStringLiteral("elevation"), tr("Elevation"));
  addValue(grid, 3, 2, QStringLiteral("yaw"), tr("Yaw"));
  addValue(grid, 4, 0, QStringLiteral("source"), tr("Pose from"));
  addValue(grid, 4, 2, QStringLiteral("quality"), tr("Fit"));
  layout->addLayout(grid);
  for (const auto& key : {QStringLiteral("range"), QStringLiteral("bearing"), QStringLiteral("elevation"),
                          QStringLiteral("roll"), QStringLiteral("pitch"), QStringLiteral("yaw")}) {
    QFont value_font = values_[key]->font();
    value_font.setPointSizeF(value_font.pointSizeF() * 1.3);
    value_font.setBold(true);
    values_[key]->setFont(value_font);
  }

  auto* events_title = new QLabel(tr("Transitions and warnings"), this);
  layout->addWidget(events_title);
  events_ = new QListWidget(this);
  events_->setObjectName(QStringLiteral("trackerEvents"));
  events_->setUniformItemSizes(true);
  events_->setWordWrap(false);
  layout->addWidget(events_, 1);
  showResult(core::FrameResult{});
  clearHistory();
}

QLabel* TrackerPanel::addValue(QGridLayout* grid, int row, int column, const QString& key, const QString& title) {
  auto* name = new QLabel(title + QLatin1Char(':'), this);
  auto* value = new QLabel(QStringLiteral("—"), this);
  value->setObjectName(QStringLiteral("tracker_") + key);
  value->setTextInteractionFlags(Qt::TextSelectableByMouse);
  value->setMinimumWidth(90);
  grid->addWidget(name, row, column);
  grid->addWidget(value, row, column + 1);
  values_[key] = value;
  return value;
}

void TrackerPanel::setModel(const core::UuvModel& uuv) { led_count_ = uuv.leds.size(); }

void TrackerPanel::clearHistory() {
  events_->clear();
  timeline_->clear();
  last_state_.reset();
}

void TrackerPanel::showAlarms(const std::vector<Alarm>& alarms) {
  QStringList lines;
  for (const auto& alarm : alarms) {
    QString line = QString::fromStdString(toString(alarm.kind));
    if (!alarm.reason.empty()) line += QStringLiteral(": ") + QString::fromStdString(alarm.reason);
    lines << line.toHtmlEscaped();
  }
  banner_text_->setText(lines.join(QStringLiteral("<br>")));
  banner_->setVisible(!alarms.empty());
}

bool TrackerPanel::alarmShown() const { return !banner_->isHidden(); }

QString TrackerPanel::alarmText() const { return banner_->isHidden() ? QString() : banner_text_->text(); }

QString TrackerPanel::valueText(const QString& key) const {
  if (key == QLatin1String("state")) return state_->text();
  const auto found = values_.find(key);
  return found == values_.end() ? QString() : found->second->text();
}

QStringList TrackerPanel::events() const {
  QStringList texts;
  for (int i = 0; i < events_->count(); ++i) texts << events_->item(i)->text();
  return texts;
}

void TrackerPanel::addEvent(double time_s, const QString& text, const QColor& colour) {
  auto* item = new QListWidgetItem(QStringLiteral("t=%1 s  %2").arg(time_s, 0, 'f', 2).arg(text));
  item->setForeground(colour);
  events_->insertItem(0, item);
  while (events_->count() > max_events_) delete events_->takeItem(events_->count() - 1);
}

void TrackerPanel::showWarning(const QString& text) { addEvent(last_time_s_, text, QColor(208, 48, 48)); }

void TrackerPanel::showResult(const core::FrameResult& result) {
  const double time_s = result.timestamp_ns * 1e-9;
  last_time_s_ = time_s;
  const QColor colour = colourForState(result.state);
  state_->setText(QString::fromStdString(core::toString(result.state)));
  QPalette palette = state_->palette();
  palette.setColor(QPalette::Window, colour);
  palette.setColor(QPalette::WindowText, Qt::white);
  state_->setPalette(palette);
  if (result.frame || result.timestamp_ns != 0) timeline_->addSample(time_s, result.state);

  for (const auto& event : result.events) addEvent(time_s, QString::fromStdString(event), colour.darker(130));
  if (!result.frame_problem.empty() && result.events.empty())
    addEvent(time_s, QString::fromStdString("frame skipped: " + result.frame_problem), QColor(208, 48, 48));
  // The console may skip frames; a state change whose reason was in a skipped frame still
  // shows in the timeline.
  if (last_state_ && *last_state_ != result.state && result.events.empty())
    addEvent(time_s,
             tr("%1 -> %2 (reason in a frame the view skipped)")
                 .arg(QString::fromStdString(core::toString(*last_state_)),
                      QString::fromStdString(core::toString(result.state))),
             colour.darker(130));
  last_state_ = result.state;

  const QString of_model = led_count_ > 0 ? QStringLiteral(" of %1").arg(led_count_) : QString();
  values_[QStringLiteral("leds")]->setText(
      QStringLiteral("%1 / %2%3").arg(result.tracks.size()).arg(result.identifiedLedCount()).arg(of_model));
  values_[QStringLiteral("detections")]->setText(QString::number(result.detections.size()));

  const auto pose = result.bestPose();
  const QString none = QStringLiteral("—");
  if (pose && pose->isFinite()) {
    values_[QStringLiteral("range")]->setText(QStringLiteral("%1 m").arg(pose->range_m(), 0, 'f', 2));
    values_[QStringLiteral("bearing")]->setText(degrees(pose->bearing_rad()));
    values_[QStringLiteral("elevation")]->setText(degrees(pose->elevation_rad()));
    values_[QStringLiteral("roll")]->setText(degrees(pose->roll_rad));
    values_[QStringLiteral("pitch")]->setText(degrees(pose->pitch_rad));
    values_[QStringLiteral("yaw")]->setText(degrees(pose->yaw_rad));
  } else {
    const bool homing = result.measurement && result.measurement->homing_only;
    values_[QStringLiteral("range")]->setText(none);
    values_[QStringLiteral("bearing")]->setText(homing ? degrees(result.measurement->bearing_rad) : none);
    values_[QStringLiteral("elevation")]->setText(homing ? degrees(result.measurement->elevation_rad) : none);
    values_[QStringLiteral("roll")]->setText(none);
    values_[QStringLiteral("pitch")]->setText(none);
    values_[QStringLiteral("yaw")]->setText(none);
  }

  QString source = none;
  QString quality = none;
  if (result.estimate && result.estimate->valid) {
    source = tr("filter");
    const double range_sd = std::sqrt(std::max(0.0, result.estimate->covariance.topLeftCorner<3, 3>().trace()));
    quality = tr("σ pos %1 m").arg(range_sd, 0, 'f', 3);
  }
  if (result.measurement) {
    const auto& m = *result.measurement;
    if (source == none)
      source = m.valid ? QString::fromStdString(m.solver_id) : m.homing_only ? tr("homing only") : tr("no pose");
    if (m.valid || m.homing_only) {
      QString notes = tr("%1 LEDs, rms %2 px").arg(m.n_leds).arg(m.reprojection_rms_px, 0, 'f', 2);
      if (m.ambiguous) notes += tr(", ambiguous");
      if (m.restricted_step_used) notes += tr(", restricted step");
      quality = quality == none ? notes : quality + QStringLiteral("; ") + notes;
    } else if (!m.message.empty()) {
      quality = QString::fromStdString(m.message);
    }
  }
  values_[QStringLiteral("source")]->setText(source);
  values_[QStringLiteral("quality")]->setText(quality);
  values_[QStringLiteral("quality")]->setToolTip(quality);
}

}  // namespace docksight::ui
