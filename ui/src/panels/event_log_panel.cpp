#include "docksight/ui/panels/event_log_panel.hpp"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>

namespace docksight::ui {

EventLogPanel::EventLogPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("eventLogPanel"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  list_ = new QListWidget(this);
  list_->setObjectName(QStringLiteral("eventLogList"));
  list_->setUniformItemSizes(true);
  layout->addWidget(list_, 1);
  auto* buttons = new QHBoxLayout();
  auto* save = new QPushButton(tr("Save events.csv..."), this);
  save->setObjectName(QStringLiteral("eventLogSave"));
  connect(save, &QPushButton::clicked, this, &EventLogPanel::saveCsv);
  buttons->addStretch(1);
  buttons->addWidget(save);
  layout->addLayout(buttons);
}

QColor EventLogPanel::colourFor(EventSeverity severity) {
  switch (severity) {
    case EventSeverity::Alarm: return {208, 48, 48};
    case EventSeverity::Warning: return {200, 130, 0};
    case EventSeverity::Info: break;
  }
  return QColor();
}

void EventLogPanel::setLog(EventLog* log) {
  disconnect(added_);
  disconnect(cleared_);
  log_ = log;
  if (log_) {
    added_ = connect(log_, &EventLog::entryAdded, this, &EventLogPanel::addLine);
    cleared_ = connect(log_, &EventLog::cleared, this, &EventLogPanel::rebuild);
  }
  rebuild();
}

QStringList EventLogPanel::lines() const {
  QStringList texts;
  for (int i = 0; i < list_->count(); ++i) texts << list_->item(i)->text();
  return texts;
}

void EventLogPanel::addLine(const EventEntry& entry) {
  const QString frame_time =
      entry.frame_time_s ? QStringLiteral("t=%1 s").arg(*entry.frame_time_s, 0, 'f', 2) : QStringLiteral("—");
  auto* item = new QListWidgetItem(QStringLiteral("%1  %2  %3 %4  %5")
                                       .arg(entry.wall_time.toLocalTime().toString(QStringLiteral("HH:mm:ss.zzz")),
                                            frame_time, QString::fromStdString(toString(entry.severity)),
                                            QString::fromStdString(toString(entry.origin)),
                                            QString::fromStdString(entry.text)));
  if (const QColor colour = colourFor(entry.severity); colour.isValid()) item->setForeground(colour);
  if (entry.severity == EventSeverity::Alarm) {
    QFont font = item->font();
    font.setBold(true);
    item->setFont(font);
  }
  list_->insertItem(0, item);
  while (list_->count() > max_lines_) delete list_->takeItem(list_->count() - 1);
}

void EventLogPanel::rebuild() {
  list_->clear();
  if (!log_) return;
  const auto& entries = log_->entries();
  const std::size_t first = entries.size() > static_cast<std::size_t>(max_lines_) ? entries.size() - max_lines_ : 0;
  for (std::size_t i = first; i < entries.size(); ++i) addLine(entries[i]);
}

void EventLogPanel::saveCsv() {
  if (!log_) return;
  const QString path = QFileDialog::getSaveFileName(this, tr("Save event log"), QStringLiteral("events.csv"),
                                                    tr("CSV files (*.csv)"));
  if (path.isEmpty()) return;
  if (auto saved = log_->writeCsv(path.toStdString()); !saved)
    QMessageBox::warning(this, tr("Event log"), QString::fromStdString(saved.message()));
}

}  // namespace docksight::ui
