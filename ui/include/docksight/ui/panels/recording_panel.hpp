#pragma once
// The record button and what a running recording shows: its directory, duration, size on disk,
// the writer's queue depth and high-water mark, and the frames refused because the disk did
// not keep up (red when any). The directory field starts at a new timestamped name under the
// recordings folder; it must name a new or empty directory. The panel asks for recording
// (recordRequested) and shows a RecordingController; the window does the starting.
#include <QString>
#include <QWidget>

class QLabel;
class QLineEdit;
class QPushButton;

namespace docksight::ui {

class RecordingController;

class RecordingPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit RecordingPanel(RecordingController* controller, QWidget* parent = nullptr);

  QString directoryText() const;
  void setDirectoryText(const QString& directory);
  // Shows a refusal (no session, a directory that is not empty) under the button.
  void showError(const QString& message);

  QPushButton* recordButton() const { return record_; }
  QLabel* overflowLabel() const { return overflow_; }
  QLabel* statusLabel() const { return status_; }

 Q_SIGNALS:
  void recordRequested(const QString& directory);
  void stopRequested();

 private:
  void refresh();
  void browse();

  RecordingController* controller_;
  QLineEdit* directory_ = nullptr;
  QPushButton* browse_ = nullptr;
  QPushButton* record_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* duration_ = nullptr;
  QLabel* size_ = nullptr;
  QLabel* queue_ = nullptr;
  QLabel* overflow_ = nullptr;
};

}  // namespace docksight::ui
