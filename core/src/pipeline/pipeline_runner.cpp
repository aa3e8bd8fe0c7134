#include "docksight/pipeline/pipeline_runner.hpp"

#include <chrono>

namespace docksight::core {

namespace {

using Clock = std::chrono::steady_clock;

// Frames per second over a sliding one-second window.
class RateMeter final {
 public:
  double tick() {
    const auto now = Clock::now();
    stamps_.push_back(now);
    while (!stamps_.empty() && now - stamps_.front() > std::chrono::seconds(1)) stamps_.pop_front();
    return static_cast<double>(stamps_.size());
  }

 private:
  std::deque<Clock::time_point> stamps_;
};

}  // namespace

PipelineRunner::PipelineRunner(std::unique_ptr<Pipeline> pipeline, QObject* parent)
    : QObject(parent), pipeline_(std::move(pipeline)) {
  qRegisterMetaType<std::shared_ptr<const FrameResult>>();
  owners_ = pipeline_->parameterOwners();
  for (const auto& owner : owners_) values_[owner] = pipeline_->valuesOf(owner);
  exposure_mode_ = pipeline_->exposureMode();
}

PipelineRunner::~PipelineRunner() { stop(); }

Status PipelineRunner::start() {
  if (running_) return Status::ok();
  if (auto s = pipeline_->start(); !s) return s;
  stopping_ = false;
  source_done_ = false;
  running_ = true;
  acquisition_thread_ = std::thread([this] { acquisitionLoop(); });
  processing_thread_ = std::thread([this] { processingLoop(); });
  return Status::ok();
}

void PipelineRunner::stop() {
  if (!running_.exchange(false)) return;
  stopping_ = true;
  // Under each waiter's mutex, so that none checks stopping_ just before it is set and then
  // sleeps through the notification.
  { std::lock_guard lock(pause_mutex_); }
  pause_changed_.notify_all();
  { std::lock_guard lock(frame_mutex_); }
  frame_ready_.notify_all();
  frame_taken_.notify_all();
  if (acquisition_thread_.joinable()) acquisition_thread_.join();
  {
    std::lock_guard lock(frame_mutex_);
    source_done_ = true;
  }
  frame_ready_.notify_all();
  if (processing_thread_.joinable()) processing_thread_.join();
  pipeline_->stop();
}

// A live control on the processing thread: a refusal, or anything it throws, is reported and
// the pipeline goes on with what it had.
void PipelineRunner::runCommand(const std::function<Status(Pipeline&)>& command) {
  Status status = Status::ok();
  try {
    status = command(*pipeline_);
  } catch (const std::exception& e) {
    status = Status::error(std::string("the change failed: ") + e.what());
  }
  if (!status) Q_EMIT commandFailed(QString::fromStdString(status.message()));
}

void PipelineRunner::acquisitionLoop() {
  RateMeter rate;
  SourceHealth health;
  while (!stopping_) {
    {
      std::unique_lock lock(pause_mutex_);
      pause_changed_.wait(lock, [this] { return stopping_ || !paused_ || steps_ > 0; });
      if (stopping_) break;
      if (paused_) --steps_;
    }
    SourceCommands commands;
    {
      std::lock_guard lock(commands_mutex_);
      commands = source_commands_;
      source_commands_ = {};
    }
    if (commands.exposure_us || commands.gain_db || commands.source_parameters)
      if (auto s = pipeline_->applySourceCommands(commands); !s)
        Q_EMIT commandFailed(QString::fromStdString(s.message()));
    Result<FramePtr> frame = Status::error("no frame");
    try {
      frame = pipeline_->source()->grab();
    } catch (const std::exception& e) {
      // A source's failure, however it fails, ends acquisition with its reason.
      frame = Status::error(std::string("the source failed: ") + e.what());
    }
    const auto grabbed_at = Clock::now();
    const SourceHealth now_health = pipeline_->source()->health();
    std::vector<std::string> health_events = healthChangeEvents(pipeline_->sourceId(), health, now_health);
    health = now_health;
    {
      std::lock_guard lock(result_mutex_);
      counters_.source = health;
    }
    if (!health_events.empty()) {
      std::lock_guard lock(frame_mutex_);
      source_events_.insert(source_events_.end(), health_events.begin(), health_events.end());
    }
    const StatusCode code = frame.status().code();
    if (!frame && code != StatusCode::EndOfStream) {
      {
        std::lock_guard lock(result_mutex_);
        ++counters_.acquisition_errors;
      }
      // No frame carries this reason; the signal does (queued, so a view never misses it).
      Q_EMIT sourceFailed(QString::fromStdString(frame.error()));
      if (code == StatusCode::Timeout || code == StatusCode::Disconnected) {
        // Time passed without a frame: the tracker must hear of it to go Lost on time.
        {
          std::lock_guard lock(frame_mutex_);
          missing_frame_ = std::make_pair(frame.error(), grabbed_at);
        }
        frame_ready_.notify_one();
        continue;
      }
    }
    if (!frame) {
      {
        std::lock_guard lock(frame_mutex_);
        source_done_ = true;
      }
      frame_ready_.notify_all();
      Q_EMIT sourceFinished(QString::fromStdString(frame.error()));
      return;
    }
    // A source that is not live waits for its reader: nothing of it is dropped. Read here, on
    // the thread that talks to the source, since a live parameter change may change it.
    const bool waits_for_reader = !pipeline_->source()->capabilities().live;
    bool dropped = false;
    {
      std::unique_lock lock(frame_mutex_);
      if (waits_for_reader) frame_taken_.wait(lock, [this] { return !waiting_frame_ || stopping_; });
      if (stopping_) return;
      dropped = static_cast<bool>(waiting_frame_);
      waiting_frame_ = frame.value();
    }
    frame_ready_.notify_one();
    std::lock_guard lock(result_mutex_);
    ++counters_.frames_acquired;
    if (dropped) ++counters_.frames_dropped;
    counters_.acquisition_fps = rate.tick();
  }
}

void PipelineRunner::processingLoop() {
  RateMeter rate;
  while (true) {
    FramePtr frame;
    std::optional<std::pair<std::string, Clock::time_point>> missing;
    std::vector<std::string> source_events;
    {
      std::unique_lock lock(frame_mutex_);
      frame_ready_.wait(lock, [this] { return waiting_frame_ || missing_frame_ || source_done_ || stopping_; });
      if (stopping_ || (!waiting_frame_ && source_done_)) return;
      frame = std::move(waiting_frame_);
      waiting_frame_.reset();
      // A frame that came after the gap makes the gap's note moot.
      if (!frame) missing = std::move(missing_frame_);
      missing_frame_.reset();
      source_events.swap(source_events_);
    }
    frame_taken_.notify_one();
    std::deque<std::function<Status(Pipeline&)>> commands;
    {
      std::lock_guard lock(commands_mutex_);
      commands.swap(commands_);
    }
    for (auto& command : commands) runCommand(command);

    const auto started = Clock::now();
    auto result = std::make_shared<FrameResult>(
        frame ? pipeline_->process(frame)
              : pipeline_->processMissingFrame(missing->first, pipeline_->frameTimeAt(missing->second)));
    result->events.insert(result->events.begin(), source_events.begin(), source_events.end());
    {
      const SourceCommands wanted = pipeline_->takeSourceCommands();
      std::lock_guard lock(commands_mutex_);
      if (wanted.exposure_us) source_commands_.exposure_us = wanted.exposure_us;
      if (wanted.gain_db) source_commands_.gain_db = wanted.gain_db;
      if (wanted.source_parameters) source_commands_.source_parameters = wanted.source_parameters;
    }
    std::map<std::string, ParameterSet> values;
    for (const auto& owner : owners_) values[owner] = pipeline_->valuesOf(owner);
    {
      std::lock_guard lock(result_mutex_);
      latest_ = result;
      values_ = std::move(values);
      if (frame) {
        ++counters_.frames_processed;
        counters_.processing_fps = rate.tick();
      } else {
        ++counters_.frames_missing;
      }
      if (!result->frame_problem.empty()) ++counters_.frames_refused;
      counters_.last_latency_us = std::chrono::duration<double, std::micro>(Clock::now() - started).count();
      counters_.stage_us.clear();
      for (const auto& timing : result->timings) counters_.stage_us[timing.stage] = timing.duration_us;
      for (const auto& text : result->events) {
        events_.push_back({next_event_index_++, result->sequence, result->timestamp_ns, text});
        if (events_.size() > kEventHistory) events_.pop_front();
      }
    }
    {
      std::lock_guard lock(sink_mutex_);
      for (const auto& [id, sink] : sinks_) sink(result);
    }
    if (!notify_pending_.exchange(true)) Q_EMIT resultAvailable();
  }
}

void PipelineRunner::setPaused(bool paused) {
  {
    std::lock_guard lock(pause_mutex_);
    paused_ = paused;
    steps_ = 0;
  }
  pause_changed_.notify_all();
}

bool PipelineRunner::isPaused() const {
  std::lock_guard lock(pause_mutex_);
  return paused_;
}

void PipelineRunner::step() {
  {
    std::lock_guard lock(pause_mutex_);
    if (!paused_) return;
    ++steps_;
  }
  pause_changed_.notify_all();
}

std::uint64_t PipelineRunner::addResultSink(ResultSink sink) {
  std::lock_guard lock(sink_mutex_);
  const std::uint64_t id = next_sink_id_++;
  if (sink) sinks_[id] = std::move(sink);
  return id;
}

void PipelineRunner::removeResultSink(std::uint64_t id) {
  std::lock_guard lock(sink_mutex_);
  sinks_.erase(id);
}

std::shared_ptr<const FrameResult> PipelineRunner::latestResult() const {
  // Reading the newest result re-arms the notification.
  notify_pending_.store(false);
  std::lock_guard lock(result_mutex_);
  return latest_;
}

std::vector<RunnerEvent> PipelineRunner::eventsSince(std::uint64_t& cursor) const {
  std::lock_guard lock(result_mutex_);
  std::vector<RunnerEvent> events;
  for (const auto& event : events_)
    if (event.index >= cursor) events.push_back(event);
  cursor = next_event_index_;
  return events;
}

RunnerCounters PipelineRunner::counters() const {
  std::lock_guard lock(result_mutex_);
  return counters_;
}

ParameterSet PipelineRunner::valuesOf(const std::string& owner) const {
  std::lock_guard lock(result_mutex_);
  const auto it = values_.find(owner);
  return it == values_.end() ? ParameterSet{} : it->second;
}

void PipelineRunner::enqueue(std::function<Status(Pipeline&)> command) {
  if (!running_) {
    runCommand(command);
    std::lock_guard lock(result_mutex_);
    for (const auto& owner : owners_) values_[owner] = pipeline_->valuesOf(owner);
    return;
  }
  std::lock_guard lock(commands_mutex_);
  commands_.push_back(std::move(command));
}

void PipelineRunner::setParameter(const std::string& owner, const std::string& name, const ParameterValue& value) {
  enqueue([owner, name, value](Pipeline& p) { return p.setParameter(owner, name, value); });
}

void PipelineRunner::setIgnoreMask(const cv::Mat& mask) {
  const cv::Mat copy = mask.clone();
  enqueue([copy](Pipeline& p) {
    p.setIgnoreMask(copy);
    return Status::ok();
  });
}

void PipelineRunner::setExposureMode(ExposureMode mode) {
  exposure_mode_ = mode;
  enqueue([mode](Pipeline& p) {
    p.setExposureMode(mode);
    return Status::ok();
  });
}

void PipelineRunner::setManualExposure(double exposure_us) {
  enqueue([exposure_us](Pipeline& p) { return p.setManualExposure(exposure_us); });
}

void PipelineRunner::setManualGain(double gain_db) {
  enqueue([gain_db](Pipeline& p) { return p.setManualGain(gain_db); });
}

void PipelineRunner::resetTracker() {
  enqueue([](Pipeline& p) {
    p.reset();
    return Status::ok();
  });
}

}  // namespace docksight::core
