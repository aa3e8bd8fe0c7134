#include "docksight/ui/session/replay_controller.hpp"

#include <algorithm>

#include <QDir>
#include <QFileInfo>

#include "docksight/parameters.hpp"
#include "docksight/tracker_state.hpp"
#include "docksight/ui/session/session_configuration.hpp"

namespace docksight::ui {

namespace {

// The parameters of the replaying source the controller drives (see the header).
constexpr const char* kStartFrame = "start_frame";
constexpr const char* kSpeed = "speed";
constexpr const char* kRealTime = "real_time";
constexpr const char* kLoop = "loop";

}  // namespace

ReplayController::ReplayController(std::shared_ptr<core::PluginRegistry> registry, RunSession run, QObject* parent)
    : QObject(parent), registry_(std::move(registry)), run_(std::move(run)) {}

ReplayController::~ReplayController() { detach(); }

const core::PluginInfo* ReplayController::replaySource(const core::PluginRegistry& registry) {
  for (const core::PluginInfo* info : registry.ofKind(core::PluginKind::Source)) {
    if (info->hints.input_kind != "directory" || info->hints.input_contains != "frames.csv") continue;
    if (!core::findSpec(info->schema, kStartFrame) || !core::findSpec(info->schema, kSpeed) ||
        !core::findSpec(info->schema, kRealTime))
      continue;
    return info;
  }
  return nullptr;
}

core::Status ReplayController::open(const QString& directory, const core::Configuration& base, bool paused) {
  const core::PluginInfo* source = registry_ ? replaySource(*registry_) : nullptr;
  if (!source) return core::Status::error("no installed source plugin replays recordings");
  auto reader = core::SequenceReader::open(directory.toStdString());
  if (!reader) return reader.status();
  core::Configuration configuration = base;
  const QString saved = QDir(directory).filePath(QStringLiteral("configuration.json"));
  if (QFileInfo::exists(saved)) {
    auto loaded = core::loadConfiguration(saved.toStdString(), base, core::ConfigurationLayer::User);
    if (!loaded) return loaded.status();
    configuration = std::move(loaded).value();
  }
  std::shared_ptr<const core::RecordedResults> recorded;
  QString recorded_problem;
  const QString results = QDir(directory).filePath(QStringLiteral("results.csv"));
  if (QFileInfo::exists(results)) {
    auto loaded = core::RecordedResults::load(results.toStdString());
    if (loaded) recorded = std::make_shared<const core::RecordedResults>(std::move(loaded).value());
    else recorded_problem = QString::fromStdString(loaded.error());
  }

  source_id_ = source->id;
  directory_ = directory;
  frames_ = reader.value()->frames();
  recorded_ = std::move(recorded);
  paused_ = paused;
  configuration.source = source_id_;
  QJsonObject& parameters = configuration.parameters[source_id_];
  parameters = QJsonObject{};
  parameters.insert(QString::fromStdString(source->hints.input_parameter), directory);
  parameters.insert(kLoop, false);
  const core::Status started = restart(std::move(configuration), 0, false);
  if (!started) return started;
  if (!recorded_problem.isEmpty())
    Q_EMIT failed(tr("the recorded results are not shown: %1").arg(recorded_problem));
  Q_EMIT opened(directory_);
  return started;
}

core::Status ReplayController::restart(core::Configuration configuration, std::size_t start_frame,
                                       bool show_first_frame) {
  if (!registry_) return core::Status::error("no plugin registry");
  QJsonObject& parameters = configuration.parameters[source_id_];
  parameters.insert(kStartFrame, static_cast<double>(start_frame));
  parameters.insert(kRealTime, speed_ > 0.0);
  if (speed_ > 0.0) parameters.insert(kSpeed, speed_);
  auto session = PipelineSession::create(registry_, configuration);
  if (!session) return session.status();
  // Paused before it starts: a paused replay that seeks shows the one frame it landed on.
  const bool paused = paused_;
  session.value()->runner().setPaused(paused);
  // Followed before it starts, so that its first frame is compared too.
  attach(session.value().get());
  const core::Status started = run_(std::move(session).value());
  if (!started) return started;
  if (paused && show_first_frame && runner_) {
    paused_ = true;
    session_->runner().setPaused(true);
    session_->runner().step();
  }
  Q_EMIT stateChanged();
  return started;
}

void ReplayController::attach(PipelineSession* session) {
  if (session && runner_ == &session->runner()) return;  // already followed (restart())
  const bool was_active = isActive();
  detach();
  const bool ours = session && !directory_.isEmpty() && session->configuration().source == source_id_ &&
                    [&] {
                      const auto it = session->configuration().parameters.find(source_id_);
                      const core::PluginInfo* info =
                          registry_ ? registry_->find(core::PluginKind::Source, source_id_) : nullptr;
                      return it != session->configuration().parameters.end() && info &&
                             it->second.value(QString::fromStdString(info->hints.input_parameter)).toString() ==
                                 directory_;
                    }();
  if (!ours) {
    if (was_active) Q_EMIT closed();
    return;
  }
  session_ = session;
  core::PipelineRunner& runner = session->runner();
  runner_ = &runner;
  paused_ = runner.isPaused();
  const core::ParameterSet values = runner.valuesOf(source_id_);
  speed_ = values.getBool(kRealTime, true) ? values.getDouble(kSpeed, 1.0) : 0.0;
  current_index_ = -1;
  comparison_ = std::make_shared<Comparison>();
  if (recorded_) {
    sink_id_ = runner.addResultSink([comparison = comparison_, recorded = recorded_](
                                        std::shared_ptr<const core::FrameResult> result) {
      if (!result->frame) return;  // a gap: no frame, nothing recorded for it
      const core::RecordedFrameResult* row = recorded->find(result->sequence);
      if (!row) return;
      std::optional<core::Pose> pose = result->bestPose();
      if (pose && !pose->isFinite()) pose.reset();
      std::lock_guard lock(comparison->mutex);
      comparison->difference.add(result->sequence, result->single_frame ? std::string("single_frame") : core::toString(result->state), pose, *row);
    });
  }
  Q_EMIT stateChanged();
}

void ReplayController::detach() {
  if (runner_ && sink_id_ != 0) runner_->removeResultSink(sink_id_);
  sink_id_ = 0;
  runner_.clear();
  session_ = nullptr;
}

void ReplayController::play() {
  if (!runner_) return;
  paused_ = false;
  runner_->setPaused(false);
  Q_EMIT stateChanged();
}

void ReplayController::pause() {
  if (!runner_) return;
  paused_ = true;
  runner_->setPaused(true);
  Q_EMIT stateChanged();
}

void ReplayController::stepFrame() {
  if (!runner_) return;
  if (!paused_) pause();
  runner_->step();
}

core::Status ReplayController::seek(int index) {
  if (!runner_) return core::Status::error("no recording is playing");
  if (index < 0 || index >= frameCount())
    return core::Status::error("frame index " + std::to_string(index) + " is outside the recording (0 to " +
                               std::to_string(frameCount() - 1) + ")");
  return restart(configurationInForce(*session_), static_cast<std::size_t>(index), true);
}

core::Status ReplayController::reprocess() {
  if (!runner_) return core::Status::error("no recording is playing");
  return restart(configurationInForce(*session_), 0, true);
}

void ReplayController::setSpeed(double multiplier) {
  speed_ = multiplier > 0.0 ? std::clamp(multiplier, 0.25, 8.0) : 0.0;
  if (runner_) {
    runner_->setParameter(source_id_, kRealTime, speed_ > 0.0);
    if (speed_ > 0.0) runner_->setParameter(source_id_, kSpeed, speed_);
  }
  Q_EMIT stateChanged();
}

int ReplayController::indexOfFrame(std::uint64_t frame) const {
  const auto it = std::lower_bound(frames_.begin(), frames_.end(), frame,
                                   [](const core::SequenceFrameInfo& info, std::uint64_t f) { return info.frame < f; });
  return it != frames_.end() && it->frame == frame ? static_cast<int>(it - frames_.begin()) : -1;
}

std::uint64_t ReplayController::frameNumberAt(int index) const {
  if (index < 0 || index >= frameCount()) return 0;
  return frames_[static_cast<std::size_t>(index)].frame;
}

ReplayController::Difference ReplayController::difference() const {
  if (!comparison_) return {};
  std::lock_guard lock(comparison_->mutex);
  return {comparison_->difference.run(), comparison_->difference.last()};
}

void ReplayController::noteResult(const core::FrameResult& result) {
  if (!runner_ || !result.frame) return;
  const int index = indexOfFrame(result.sequence);
  if (index < 0 || index == current_index_) return;
  current_index_ = index;
  Q_EMIT positionChanged(index);
}

}  // namespace docksight::ui
