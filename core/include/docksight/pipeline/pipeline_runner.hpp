#pragma once
// Runs a Pipeline live: acquisition on its own thread (the only thread that talks to the
// source), processing on a worker, results published for any number of readers. The newest
// frame wins: when processing falls behind, the waiting frame is replaced and counted as
// dropped; when a view falls behind, it simply reads the newest result. Nothing here waits for
// a view. Threads stop cooperatively.
//
// Two exceptions to "the newest wins": a source that is not live (a recording played as fast as
// possible, the simulator running free) is never dropped from, acquisition waits for processing
// instead, so that replaying a recording processes every frame of it; and a result sink
// (addResultSink) receives every processed result, in order, for a consumer that must see them
// all (the recorder).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>
#include <string>
#include <thread>

#include <QObject>
#include <QString>

#include "docksight/frame_result.hpp"
#include "docksight/pipeline/pipeline.hpp"

namespace docksight::core {

struct RunnerCounters final {
  std::uint64_t frames_acquired = 0;
  std::uint64_t frames_processed = 0;
  std::uint64_t frames_dropped = 0;     // replaced before processing reached them
  std::uint64_t acquisition_errors = 0; // the source failed, timed out or was disconnected
  std::uint64_t frames_missing = 0;     // results without a frame (time passed, none came)
  std::uint64_t frames_refused = 0;     // frames no stage could use (FrameResult::frame_problem)
  double acquisition_fps = 0.0;         // over the last second of wall time
  double processing_fps = 0.0;
  double last_latency_us = 0.0;         // grab to published, last frame
  std::map<std::string, double> stage_us;  // last frame's stage timings
  SourceHealth source;                  // the source's own health, read after each grab
};

// A FrameResult event kept by the runner, so that a view that skipped frames still learns of
// every transition and warning.
struct RunnerEvent final {
  std::uint64_t index = 0;  // runner-wide, increasing: a cursor for eventsSince()
  std::uint64_t sequence = 0;
  std::int64_t timestamp_ns = 0;
  std::string text;
};

class PipelineRunner final : public QObject {
  Q_OBJECT

 public:
  explicit PipelineRunner(std::unique_ptr<Pipeline> pipeline, QObject* parent = nullptr);
  ~PipelineRunner() override;
  PipelineRunner(const PipelineRunner&) = delete;
  PipelineRunner& operator=(const PipelineRunner&) = delete;

  Status start();
  // Asks both threads to finish and joins them; safe to call twice.
  void stop();
  bool isRunning() const { return running_.load(); }

  // Pause stops grabbing: no frame is taken from the source, and no missing frame is reported
  // to the tracker (a pause is not a camera timeout, the tracker does not go Lost). A frame
  // already grabbed is still processed. May be set before start(). step() grabs exactly one
  // frame while paused (steps accumulate); it does nothing when not paused.
  void setPaused(bool paused);
  bool isPaused() const;
  void step();

  // A sink is called on the processing thread with every result, frame or missing frame, in
  // processing order, after latestResult() shows it. It holds up processing while it runs, so
  // it must hand the result on and return (the recorder queues it). Any number may be added;
  // removeResultSink returns once a running call to that sink has returned. May be used before
  // start() and after stop().
  using ResultSink = std::function<void(std::shared_ptr<const FrameResult>)>;
  std::uint64_t addResultSink(ResultSink sink);
  void removeResultSink(std::uint64_t id);

  std::shared_ptr<const FrameResult> latestResult() const;
  RunnerCounters counters() const;
  // Events with index >= `cursor` (oldest first, at most the last kEventHistory), and moves
  // `cursor` past them.
  std::vector<RunnerEvent> eventsSince(std::uint64_t& cursor) const;
  static constexpr std::size_t kEventHistory = 256;

  // Live controls: queued and applied by the processing thread between frames. A refused
  // change is reported through commandFailed().
  void setParameter(const std::string& owner, const std::string& name, const ParameterValue& value);
  void setIgnoreMask(const cv::Mat& mask);
  void setExposureMode(ExposureMode mode);
  void setManualExposure(double exposure_us);
  void setManualGain(double gain_db);
  void resetTracker();

  // Read-only views of the pipeline that do not change while it runs.
  std::vector<std::string> parameterOwners() const { return owners_; }
  const ParameterSchema* schemaOf(const std::string& owner) const { return pipeline_->schemaOf(owner); }
  // Values in force, as of the last processed frame.
  ParameterSet valuesOf(const std::string& owner) const;
  ExposureMode exposureMode() const { return exposure_mode_.load(); }
  const CameraModel& camera() const { return pipeline_->camera(); }
  const UuvModel& uuv() const { return pipeline_->uuv(); }
  SourceCapabilities sourceCapabilities() const { return pipeline_->sourceCapabilities(); }
  std::vector<std::string> detectorIds() const { return pipeline_->detectorIds(); }

 Q_SIGNALS:
  // A new result is available (coalesced: at most one pending at a time; read latestResult()).
  void resultAvailable();
  // The source ended (end of a recording) or failed; the runner has stopped acquiring.
  void sourceFinished(const QString& reason);
  // The source failed, timed out or is disconnected, with the reason. A failure then ends
  // acquisition (sourceFinished); a timeout or a disconnection does not: the tracker is told
  // that time passed without a frame (Pipeline::processMissingFrame) and grabbing goes on.
  void sourceFailed(const QString& reason);
  void commandFailed(const QString& message);

 private:
  void acquisitionLoop();
  void processingLoop();
  void enqueue(std::function<Status(Pipeline&)> command);
  void runCommand(const std::function<Status(Pipeline&)>& command);

  std::unique_ptr<Pipeline> pipeline_;
  std::vector<std::string> owners_;
  std::thread acquisition_thread_;
  std::thread processing_thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> stopping_{false};
  mutable std::atomic<bool> notify_pending_{false};  // re-armed by latestResult()
  std::atomic<ExposureMode> exposure_mode_{ExposureMode::Auto};

  mutable std::mutex pause_mutex_;
  std::condition_variable pause_changed_;
  bool paused_ = false;
  std::uint64_t steps_ = 0;  // frames step() allows while paused

  std::mutex sink_mutex_;
  std::map<std::uint64_t, ResultSink> sinks_;
  std::uint64_t next_sink_id_ = 1;

  mutable std::mutex frame_mutex_;
  std::condition_variable frame_ready_;
  std::condition_variable frame_taken_;  // a source that is not live waits on it
  FramePtr waiting_frame_;
  bool source_done_ = false;
  // A grab that gave no frame, for the processing thread: why, and when (the newest wins).
  std::optional<std::pair<std::string, std::chrono::steady_clock::time_point>> missing_frame_;
  // Source health changes, for the next result's events.
  std::vector<std::string> source_events_;

  std::mutex commands_mutex_;
  std::deque<std::function<Status(Pipeline&)>> commands_;
  SourceCommands source_commands_;  // processing -> acquisition, under commands_mutex_

  mutable std::mutex result_mutex_;
  std::shared_ptr<const FrameResult> latest_;
  std::map<std::string, ParameterSet> values_;
  RunnerCounters counters_;
  std::deque<RunnerEvent> events_;
  std::uint64_t next_event_index_ = 0;
};

}  // namespace docksight::core

Q_DECLARE_METATYPE(std::shared_ptr<const docksight::core::FrameResult>)
