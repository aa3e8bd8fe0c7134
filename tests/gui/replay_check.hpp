#pragma once
// For tests that record a console session and replay it: wait for a run to end, replay a
// recording through the console's replay path as fast as possible while recording the replay,
// and compare the two results.csv files.
#include <QDir>
#include <QSignalSpy>
#include <QTest>

#include "docksight/io/csv.hpp"
#include "docksight/io/results_comparison.hpp"
#include "docksight/ui/session/recording_controller.hpp"
#include "docksight/ui/session/replay_controller.hpp"
#include "docksight/ui/shell/console_options.hpp"
#include "docksight/ui/shell/main_window.hpp"

namespace docksight::tests {

// True when the source finished and the runner processed `frames` frames.
inline bool waitForEnd(core::PipelineRunner& runner, QSignalSpy& finished, std::uint64_t frames) {
  if (!QTest::qWaitFor([&] { return finished.count() > 0; }, 240000)) return false;
  return QTest::qWaitFor([&] { return runner.counters().frames_processed >= frames; }, 60000);
}

inline core::Result<core::CsvTable> readResults(const QString& directory) {
  return core::readCsv(QDir(directory).filePath(QStringLiteral("results.csv")).toStdString());
}

// Replays `recorded` in `window` (its own configuration over the console's defaults, every frame
// processed), records the replay into `replayed` and compares the results.
inline core::Result<core::ResultsComparison> replayAndCompare(ui::MainWindow& window, const QString& recorded,
                                                              const QString& replayed) {
  ui::ReplayController* replay = window.replayController();
  replay->setSpeed(0.0);
  auto base = ui::consoleDefaultConfiguration();
  if (!base) return base.status();
  if (auto opened = replay->open(recorded, base.value(), true); !opened) return opened;
  core::PipelineRunner& runner = window.session()->runner();
  if (!runner.isPaused()) return core::Status::error("the replay did not open paused");
  QSignalSpy finished(&runner, &core::PipelineRunner::sourceFinished);
  ui::RecordingController* recorder = window.recordingController();
  if (auto started = recorder->start(*window.session(), replayed); !started) return started;
  replay->play();
  if (!waitForEnd(runner, finished, static_cast<std::uint64_t>(replay->frameCount())))
    return core::Status::error("the replay did not reach its end");
  if (auto stopped = recorder->stop(); !stopped) return stopped;
  auto a = readResults(recorded);
  if (!a) return a.status();
  auto b = readResults(replayed);
  if (!b) return b.status();
  return core::compareResults(a.value(), b.value(), {}, "recorded", "replayed");
}

// What differs, for a failure message.
inline QString describeDifference(const core::ResultsComparison& comparison) {
  return QStringLiteral("%1 columns differ, first %2; %3 state disagreements")
      .arg(comparison.differing_columns.size())
      .arg(comparison.differing_columns.empty() ? QString()
                                                : QString::fromStdString(comparison.differing_columns.front().column))
      .arg(comparison.state_disagreements.size());
}

}  // namespace docksight::tests
