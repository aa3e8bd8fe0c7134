#pragma once
// Replay of a recording in the console: opens a recording directory with the source plugin
// that replays recordings, and drives it: play, pause, step one frame, seek, speed, and
// re-process with the current settings. When the recording holds results.csv, every new result
// is compared with the recorded one (core::ReplayDifference) on the processing thread.
//
// Which source replays: a source opened from a directory holding frames.csv (its metadata's
// input hint) whose schema has `start_frame` and `speed`. The controller names no plugin.
//
// Pause and step are the runner's (no frame grabbed, the tracker keeps its state). Speed is the
// source's `speed` parameter with `real_time`, changed live; "as fast as possible" turns
// real_time off, and then every frame is processed. A seek restarts the session at that frame
// (the source's start_frame): the tracker starts fresh there, as it would on a camera switched
// on at that moment. Re-process restarts at the first frame with the configuration in force
// (the plugins chosen and every live parameter value).
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <QObject>
#include <QPointer>
#include <QString>

#include "docksight/config.hpp"
#include "docksight/io/recorded_results.hpp"
#include "docksight/io/replay_difference.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/status.hpp"
#include "docksight/ui/session/pipeline_session.hpp"

namespace docksight::ui {

class ReplayController final : public QObject {
  Q_OBJECT

 public:
  // Hands a new session to the window (MainWindow::runSession), which starts it and then calls
  // attach().
  using RunSession = std::function<core::Status(std::unique_ptr<PipelineSession>)>;
  ReplayController(std::shared_ptr<core::PluginRegistry> registry, RunSession run, QObject* parent = nullptr);
  ~ReplayController() override;

  // The source plugin that replays recordings, or null when none is installed.
  static const core::PluginInfo* replaySource(const core::PluginRegistry& registry);

  // Plays the recording in `directory` with the configuration that made it
  // (DIR/configuration.json laid over `base`, when the recording has one), from its first frame,
  // at the speed last set; `paused`: nothing is grabbed until play() or stepFrame().
  core::Status open(const QString& directory, const core::Configuration& base, bool paused = false);
  // Follows the session the window now runs: a replay of this controller's recording is
  // followed (results compared), anything else ends the replay.
  void attach(PipelineSession* session);

  void play();
  void pause();
  // Pauses when playing, then processes exactly one more frame.
  void stepFrame();
  // Restarts at frame `index` (0-based row of frames.csv), keeping the pause and the speed.
  core::Status seek(int index);
  // `multiplier` of the recorded pace, 0.25 to 8; 0: as fast as possible.
  void setSpeed(double multiplier);
  // Restarts at the first frame with the configuration in force.
  core::Status reprocess();

  bool isActive() const { return !runner_.isNull(); }
  bool isPaused() const { return paused_; }
  double speed() const { return speed_; }
  QString directory() const { return directory_; }
  int frameCount() const { return static_cast<int>(frames_.size()); }
  // The row of frames.csv of the newest result noted, -1 before any.
  int currentIndex() const { return current_index_; }
  // The row index of frame number `frame`, -1 when the recording has no such frame.
  int indexOfFrame(std::uint64_t frame) const;
  std::uint64_t frameNumberAt(int index) const;
  // The recording's own results (results.csv), null when it has none.
  const core::RecordedResults* recorded() const { return recorded_.get(); }

  struct Difference {
    core::RunDifference run;
    std::optional<core::FrameDifference> last;
  };
  // The comparison so far of this session's results with the recorded ones.
  Difference difference() const;

  // The newest result the views show: moves the position.
  void noteResult(const core::FrameResult& result);

 Q_SIGNALS:
  void opened(const QString& directory);
  void closed();
  void positionChanged(int index);
  void stateChanged();  // paused, speed
  void failed(const QString& message);

 private:
  // Runs the recording from `start_frame`; a paused replay then shows that one frame when
  // `show_first_frame`.
  core::Status restart(core::Configuration configuration, std::size_t start_frame, bool show_first_frame);
  void detach();

  struct Comparison {
    std::mutex mutex;
    core::ReplayDifference difference;
  };

  std::shared_ptr<core::PluginRegistry> registry_;
  RunSession run_;
  std::string source_id_;
  QString directory_;
  std::vector<core::SequenceFrameInfo> frames_;
  std::shared_ptr<const core::RecordedResults> recorded_;
  PipelineSession* session_ = nullptr;  // valid while runner_ (which it owns) is
  QPointer<core::PipelineRunner> runner_;
  std::uint64_t sink_id_ = 0;
  std::shared_ptr<Comparison> comparison_;
  bool paused_ = false;
  double speed_ = 1.0;
  int current_index_ = -1;
};

}  // namespace docksight::ui
