#include "docksight/ui/session/recording_controller.hpp"

#include <QDir>

#include "docksight/io/recording_description.hpp"
#include "docksight/ui/session/session_configuration.hpp"

namespace docksight::ui {

RecordingController::RecordingController(QObject* parent) : QObject(parent) {
  poll_timer_.setInterval(250);
  connect(&poll_timer_, &QTimer::timeout, this, &RecordingController::poll);
}

RecordingController::~RecordingController() { (void)stop(); }

QString RecordingController::timestampedDirectory(const QString& parent, const QDateTime& when) {
  return QDir(parent).filePath(QStringLiteral("recording-") + when.toString(QStringLiteral("yyyyMMdd-HHmmss")));
}

QString RecordingController::defaultParentDirectory() {
  return QDir::home().filePath(QStringLiteral("docksight-recordings"));
}

core::Status RecordingController::start(PipelineSession& session, const QString& directory,
                                        core::RecordingOptions options) {
  if (writer_) return core::Status::error("already recording to " + directory_.toStdString());
  if (directory.isEmpty()) return core::Status::error("no recording directory given");
  core::PipelineRunner& runner = session.runner();
  const core::Configuration in_force = configurationInForce(session);
  QJsonObject description;
  if (session.registry())
    description = core::recordingDescription(in_force, *session.registry(), runner.sourceCapabilities());
  auto writer = core::RecordingWriter::start(directory.toStdString(), runner.camera(), runner.uuv(), description,
                                             core::replayConfiguration(in_force), options);
  if (!writer) return writer.status();
  writer_ = std::shared_ptr<core::RecordingWriter>(std::move(writer).value());
  directory_ = directory;
  overflow_reported_ = 0;
  last_stats_ = {};
  // A live camera is never held up by the disk; a source that waits for its reader waits for
  // the writer, so that nothing of it is refused.
  const auto mode = runner.sourceCapabilities().live ? core::RecordingWriter::Submit::NeverWait
                                                     : core::RecordingWriter::Submit::WaitForRoom;
  runner_ = &runner;
  sink_id_ = runner.addResultSink([writer = writer_, mode](std::shared_ptr<const core::FrameResult> result) {
    // A gap (no frame came) has nothing to record; a frame no stage could use is not a result.
    if (!result->frame || !result->frame_problem.empty()) return;
    writer->submit(std::move(result), mode);
  });
  clock_.start();
  poll_timer_.start();
  Q_EMIT started(directory_);
  return core::Status::ok();
}

core::Status RecordingController::stop() {
  if (!writer_) return core::Status::ok();
  poll_timer_.stop();
  if (runner_) runner_->removeResultSink(sink_id_);
  runner_.clear();
  stopped_duration_s_ = durationS();
  const core::Status finished = writer_->finish();
  last_stats_ = writer_->stats();
  writer_.reset();
  if (last_stats_.frames_overflowed > overflow_reported_) {
    overflow_reported_ = last_stats_.frames_overflowed;
    Q_EMIT overflowed(overflow_reported_);
  }
  Q_EMIT statsChanged();
  if (!finished) {
    Q_EMIT failed(QString::fromStdString(finished.message()));
    return finished;
  }
  Q_EMIT stopped(directory_);
  return finished;
}

core::RecordingStats RecordingController::stats() const { return writer_ ? writer_->stats() : last_stats_; }

double RecordingController::durationS() const {
  if (!writer_) return stopped_duration_s_;
  return static_cast<double>(clock_.elapsed()) * 1e-3;
}

void RecordingController::poll() {
  if (!writer_) return;
  const core::RecordingStats now = writer_->stats();
  if (now.frames_overflowed > overflow_reported_) {
    overflow_reported_ = now.frames_overflowed;
    Q_EMIT overflowed(overflow_reported_);
  }
  Q_EMIT statsChanged();
  // A failed recording takes nothing more: stop it, which reports the reason.
  if (now.failed) (void)stop();
}

}  // namespace docksight::ui
