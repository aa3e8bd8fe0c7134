#pragma once
// Records a run: every frame losslessly with its metadata and its FrameResult, in a directory
// that is a sequence directory (camera.json, uuv.json, frames/NNNNNN.png, frames.csv, truth.csv
// when the frames carry truth) with results.csv, detections.csv, configuration.json and the
// recording.json manifest beside the frames. `docksight-cli process --input DIR` and the
// sequence source read it as they read any sequence.
//
// The disk is kept off the caller's thread: submit() hands the result to a writer thread
// through a bounded queue and never waits; a full queue refuses the frame and counts it
// (recording.json and stats() say how many), nothing is dropped silently.
//
// Crash-safe by ordering: a frame's PNG is written under a temporary name and renamed into
// place, then its truth.csv row, then its frames.csv row, then its results.csv and
// detections.csv rows, each file flushed in whole rows. A recording whose writer was killed at
// any moment therefore opens: every frame frames.csv lists is complete, and no file holds half
// a row. The last frame's results row may be missing (the kill came between the two files).
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <QJsonObject>

#include "docksight/camera_model.hpp"
#include "docksight/frame_result.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

struct RecordingOptions final {
  // Frames waiting for the disk before further ones are refused: at 1392x1040 8-bit, 64 frames
  // are about 90 MB, two seconds of a 30 fps camera.
  std::size_t queue_frames = 64;
  // zlib level of the PNG frames, 0 (fastest, largest) to 9: lossless at every level.
  int png_compression = 1;
  // How often (wall time) the writer brings recording.json's counts up to date while it runs.
  double manifest_interval_s = 1.0;
};

struct RecordingStats final {
  std::uint64_t frames_submitted = 0;
  std::uint64_t frames_written = 0;
  std::uint64_t frames_overflowed = 0;     // refused because the queue was full
  std::uint64_t frames_after_failure = 0;  // not recorded because the recording had stopped
  std::uint64_t bytes_written = 0;         // frames and rows on disk
  std::size_t queue_depth = 0;
  std::size_t queue_high_water = 0;
  bool failed = false;
  std::string error;  // the failure that stopped the recording
};

class RecordingWriter final {
 public:
  // Creates `directory` (it must not exist or be empty) with the models, configuration.json and
  // recording.json (status "recording"), and starts the writer thread. `description` is what
  // recording.json records of the run beside the counts: see recordingDescription().
  // `configuration` (may be empty) is written as configuration.json, a file `--config` loads.
  static Result<std::unique_ptr<RecordingWriter>> start(const std::string& directory, const CameraModel& camera,
                                                        const UuvModel& uuv, const QJsonObject& description,
                                                        const QJsonObject& configuration,
                                                        RecordingOptions options = {});
  ~RecordingWriter();  // finishes the recording when finish() was not called
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  // Queues `result` (its frame must be set) for the writer thread; false when the frame was not
  // taken (queue full, or the recording failed), which is counted. A live camera's frames are
  // submitted with NeverWait: the disk never holds up the pipeline. A source that waits for
  // its reader (a file, the simulator running free) submits with WaitForRoom, and nothing of it
  // is refused for want of queue space.
  enum class Submit { NeverWait = 1, WaitForRoom };
  bool submit(std::shared_ptr<const FrameResult> result, Submit mode = Submit::NeverWait);
  // Writes everything queued, closes the files and writes recording.json with status
  // "complete" (or "failed" and the reason). The recording's first failure, if any.
  Status finish();
  RecordingStats stats() const;
  const std::string& directory() const { return directory_; }

 private:
  RecordingWriter() = default;
  struct Files;
  void writerLoop();
  Status writeOne(const FrameResult& result);
  Status writeManifest(const std::string& status);

  std::string directory_;
  CameraModel camera_;
  UuvModel uuv_;
  QJsonObject description_;
  RecordingOptions options_;
  std::unique_ptr<Files> files_;  // touched by the writer thread only (and finish() after it)
  std::string started_utc_;

  mutable std::mutex mutex_;
  std::condition_variable work_ready_;
  std::condition_variable room_ready_;
  std::deque<std::shared_ptr<const FrameResult>> queue_;
  bool stopping_ = false;
  bool finished_ = false;
  RecordingStats stats_;
  std::thread thread_;
};

}  // namespace docksight::core
