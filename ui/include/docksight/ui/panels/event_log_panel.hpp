#pragma once
// The Event log dock: the session's EventLog, newest first, each line coloured by severity
// (alarms red, warnings amber), with the wall time, frame time, source and text; and a button
// that saves it as events.csv.
#include <QWidget>

#include "docksight/ui/session/event_log.hpp"

class QListWidget;

namespace docksight::ui {

class EventLogPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit EventLogPanel(QWidget* parent = nullptr);

  // Follows this log (not owned; it must outlive the panel or be replaced).
  void setLog(EventLog* log);
  // The lines shown, newest first, for tests.
  QStringList lines() const;
  static QColor colourFor(EventSeverity severity);

 private:
  void addLine(const EventEntry& entry);
  void rebuild();
  void saveCsv();

  EventLog* log_ = nullptr;
  QListWidget* list_ = nullptr;
  QMetaObject::Connection added_;
  QMetaObject::Connection cleared_;
  int max_lines_ = 2000;
};

}  // namespace docksight::ui
