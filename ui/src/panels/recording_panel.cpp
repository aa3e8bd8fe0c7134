#include "docksight/ui/panels/recording_panel.hpp"

#include <QDateTime>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "docksight/ui/session/recording_controller.hpp"

namespace docksight::ui {

RecordingPanel::RecordingPanel(RecordingController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  setObjectName(QStringLiteral("recordingPanel"));
  auto* layout = new QVBoxLayout(this);
  auto* row = new QHBoxLayout();
  directory_ = new QLineEdit(this);
  directory_->setObjectName(QStringLiteral("recordingDirectory"));
  directory_->setText(RecordingController::timestampedDirectory(RecordingController::defaultParentDirectory(),
                                                                QDateTime::currentDateTime()));
  browse_ = new QPushButton(tr("..."), this);
  browse_->setToolTip(tr("Choose the recording's directory (new or empty)"));
  record_ = new QPushButton(tr("● Record"), this);
  record_->setObjectName(QStringLiteral("recordButton"));
  row->addWidget(directory_, 1);
  row->addWidget(browse_);
  row->addWidget(record_);
  layout->addLayout(row);

  auto* form = new QFormLayout();
  status_ = new QLabel(tr("not recording"), this);
  status_->setWordWrap(true);
  duration_ = new QLabel(QStringLiteral("-"), this);
  size_ = new QLabel(QStringLiteral("-"), this);
  queue_ = new QLabel(QStringLiteral("-"), this);
  overflow_ = new QLabel(QStringLiteral("0"), this);
  overflow_->setObjectName(QStringLiteral("recordingOverflow"));
  form->addRow(tr("Recording"), status_);
  form->addRow(tr("Duration"), duration_);
  form->addRow(tr("Size on disk"), size_);
  form->addRow(tr("Queue (high-water)"), queue_);
  form->addRow(tr("Frames refused"), overflow_);
  layout->addLayout(form);
  layout->addStretch(1);

  connect(browse_, &QPushButton::clicked, this, &RecordingPanel::browse);
  connect(record_, &QPushButton::clicked, this, [this] {
    if (controller_->isRecording()) Q_EMIT stopRequested();
    else Q_EMIT recordRequested(directory_->text().trimmed());
  });
  connect(controller_, &RecordingController::statsChanged, this, &RecordingPanel::refresh);
  connect(controller_, &RecordingController::started, this, &RecordingPanel::refresh);
  connect(controller_, &RecordingController::stopped, this, [this](const QString& directory) {
    refresh();
    status_->setText(tr("saved %1").arg(directory));
    // The next recording gets a new name.
    directory_->setText(RecordingController::timestampedDirectory(RecordingController::defaultParentDirectory(),
                                                                  QDateTime::currentDateTime()));
  });
  connect(controller_, &RecordingController::failed, this, [this](const QString& message) {
    refresh();
    showError(tr("recording failed: %1").arg(message));
  });
  refresh();
}

QString RecordingPanel::directoryText() const { return directory_->text(); }

void RecordingPanel::setDirectoryText(const QString& directory) { directory_->setText(directory); }

void RecordingPanel::showError(const QString& message) {
  status_->setText(message);
  status_->setStyleSheet(QStringLiteral("color: #d03030"));
}

void RecordingPanel::browse() {
  const QString directory = QFileDialog::getSaveFileName(this, tr("Record into (a new or empty directory)"),
                                                         directory_->text(), QString(), nullptr,
                                                         QFileDialog::ShowDirsOnly);
  if (!directory.isEmpty()) directory_->setText(directory);
}

void RecordingPanel::refresh() {
  const bool recording = controller_->isRecording();
  record_->setText(recording ? tr("■ Stop") : tr("● Record"));
  directory_->setEnabled(!recording);
  browse_->setEnabled(!recording);
  const core::RecordingStats stats = controller_->stats();
  if (recording) {
    status_->setText(controller_->directory());
    status_->setStyleSheet(QStringLiteral("color: #d03030; font-weight: bold"));
  } else if (status_->text() == controller_->directory()) {
    status_->setStyleSheet(QString());
  }
  const double duration_s = controller_->durationS();
  duration_->setText(QStringLiteral("%1:%2").arg(static_cast<int>(duration_s) / 60).arg(
      static_cast<int>(duration_s) % 60, 2, 10, QLatin1Char('0')));
  size_->setText(tr("%1 MB, %2 frames")
                     .arg(static_cast<double>(stats.bytes_written) * 1e-6, 0, 'f', 1)
                     .arg(stats.frames_written));
  queue_->setText(QStringLiteral("%1 (%2)").arg(stats.queue_depth).arg(stats.queue_high_water));
  overflow_->setText(QString::number(stats.frames_overflowed));
  overflow_->setStyleSheet(stats.frames_overflowed > 0 ? QStringLiteral("color: #d03030; font-weight: bold")
                                                       : QString());
}

}  // namespace docksight::ui
