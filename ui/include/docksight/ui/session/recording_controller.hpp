#pragma once
// The console's recorder: records the running session into a recording directory (the format
// of `docksight-cli record`, core::RecordingWriter) with every processed result, from the
// runner's result sink, never from the coalesced latestResult(). A live source is never held
// up by the disk: frames the writer's queue cannot take are refused and counted (overflowed()).
// A source that is not live (a recording replayed as fast as possible, the simulator running
// free) waits for the writer instead and every frame is recorded.
//
// configuration.json is the session's configuration with the values in force when the
// recording started (live parameter edits included), without its source.
#include <cstdint>
#include <memory>

#include <QDateTime>
#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include "docksight/io/recording_writer.hpp"
#include "docksight/status.hpp"
#include "docksight/ui/session/pipeline_session.hpp"

namespace docksight::ui {

class RecordingController final : public QObject {
  Q_OBJECT

 public:
  explicit RecordingController(QObject* parent = nullptr);
  ~RecordingController() override;

  // Starts recording `session` into `directory` (new or empty). Refused while recording.
  core::Status start(PipelineSession& session, const QString& directory, core::RecordingOptions options = {});
  // Detaches from the runner, writes what is queued and closes the recording; emits stopped()
  // (or failed() when the recording had failed). Nothing happens when not recording.
  core::Status stop();

  bool isRecording() const { return writer_ != nullptr; }
  // The recording's directory (the last one after stop(): files may be saved beside it).
  QString directory() const { return directory_; }
  core::RecordingStats stats() const;
  double durationS() const;  // wall time since start (to stop, once stopped)

  // "<parent>/recording-YYYYMMDD-HHMMSS": a new directory name for a recording made at `when`.
  static QString timestampedDirectory(const QString& parent, const QDateTime& when);
  // Where recordings go by default: "docksight-recordings" in the home directory.
  static QString defaultParentDirectory();

 Q_SIGNALS:
  void started(const QString& directory);
  // The count of frames refused so far rose to `count` (the disk did not keep up).
  void overflowed(quint64 count);
  // The recording is complete in `directory`.
  void stopped(const QString& directory);
  // The recording failed (disk full, a file could not be written): `message` says why. The
  // recording stops; what was written stays readable.
  void failed(const QString& message);
  // Counts changed (a few times a second while recording).
  void statsChanged();

 private:
  void poll();

  std::shared_ptr<core::RecordingWriter> writer_;  // shared with the runner's sink
  QPointer<core::PipelineRunner> runner_;
  std::uint64_t sink_id_ = 0;
  QString directory_;
  QElapsedTimer clock_;
  double stopped_duration_s_ = 0.0;
  std::uint64_t overflow_reported_ = 0;
  core::RecordingStats last_stats_;
  QTimer poll_timer_;
};

}  // namespace docksight::ui
