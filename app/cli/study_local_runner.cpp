#include "study_local_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <memory>
#include <vector>

#include <QCoreApplication>
#include <QProcess>

#include "docksight/study/study_directory.hpp"
#include "study_progress.hpp"

namespace docksight::cli {

namespace {

struct Worker {
  const core::StudyTrial* trial = nullptr;
  std::unique_ptr<QProcess> process;
  std::chrono::steady_clock::time_point started;
};

// The last non-empty line a failed worker wrote: its reason.
std::string lastLine(const QByteArray& text) {
  const QList<QByteArray> lines = text.trimmed().split('\n');
  return lines.isEmpty() ? std::string() : lines.back().trimmed().toStdString();
}

// A trial's approach length in seconds of simulated time, as far as its settings tell (0 when
// they name no start range). Trials differ in length by the start range over the speed.
double expectedApproachSeconds(const core::StudyTrial& trial) {
  const double range_m = trial.settings.value("start_range_m").toDouble(0.0);
  const double speed_mps = trial.settings.value("approach_speed_mps").toDouble(1.0);
  return speed_mps > 0.0 ? range_m / speed_mps : 0.0;
}

}  // namespace

int runStudyLocally(const core::StudyPlan& plan, const LocalRunRequest& request) {
  std::deque<const core::StudyTrial*> pending;
  std::size_t done_before = 0;
  for (const core::StudyTrial& trial : plan.trials) {
    if (core::trialDone(request.out_directory, trial)) ++done_before;
    else pending.push_back(&trial);
  }
  // Longest first: the last trials to finish are then the short ones, so no core waits long
  // at the end of the run for one long trial on the other.
  std::stable_sort(pending.begin(), pending.end(), [](const core::StudyTrial* a, const core::StudyTrial* b) {
    return expectedApproachSeconds(*a) > expectedApproachSeconds(*b);
  });
  StudyProgress progress(plan.trials.size(), done_before);
  std::fprintf(stderr, "study: %s: %zu trials, %zu to run with %d worker processes\n", plan.name.c_str(),
               plan.trials.size(), pending.size(), request.workers);
  progress.print();
  const QString program = QCoreApplication::applicationFilePath();
  std::vector<Worker> running;
  // How long worker processes were alive, against workers x wall time: what the runner's own
  // dispatching costs, whatever else the machine is doing.
  double worker_seconds = 0.0;
  const auto run_started = std::chrono::steady_clock::now();
  const std::size_t to_run = pending.size();
  while (!pending.empty() || !running.empty()) {
    while (!pending.empty() && static_cast<int>(running.size()) < request.workers) {
      Worker worker;
      worker.trial = pending.front();
      pending.pop_front();
      worker.process = std::make_unique<QProcess>();
      QStringList arguments{"study", "--plan", QString::fromStdString(request.plan_path), "--out",
                            QString::fromStdString(request.out_directory), "--trial",
                            QString::fromStdString(worker.trial->id)};
      if (request.keep_frames) arguments << "--keep-frames";
      worker.process->setProcessChannelMode(QProcess::SeparateChannels);
      worker.process->setStandardOutputFile(QProcess::nullDevice());
      worker.started = std::chrono::steady_clock::now();
      worker.process->start(program, arguments);
      running.push_back(std::move(worker));
    }
    // Wait for any worker: a short blocking wait on each in turn keeps every core busy to
    // within a fraction of a trial's length.
    for (auto it = running.begin(); it != running.end();) {
      QProcess& process = *it->process;
      if (process.state() != QProcess::NotRunning && !process.waitForFinished(20)) {
        ++it;
        continue;
      }
      const bool succeeded = process.exitStatus() == QProcess::NormalExit && process.exitCode() == 0 &&
                             core::trialDone(request.out_directory, *it->trial);
      if (!succeeded) {
        progress.finish();
        const std::string why = process.error() == QProcess::FailedToStart
                                    ? "the worker could not be started: " + process.errorString().toStdString()
                                    : process.exitStatus() == QProcess::CrashExit
                                          ? std::string("the worker crashed")
                                          : lastLine(process.readAllStandardError());
        std::fprintf(stderr, "study: trial %s failed: %s\n", it->trial->id.c_str(), why.c_str());
      }
      worker_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - it->started).count();
      progress.trialFinished(succeeded);
      progress.print();
      it = running.erase(it);
    }
  }
  progress.finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_started).count();
  const double slots = static_cast<double>(std::min<std::size_t>(static_cast<std::size_t>(request.workers), to_run));
  std::fprintf(stderr, "study: %zu of %zu trials have a summary in %s (%.2f min this run", progress.done(),
               plan.trials.size(), request.out_directory.c_str(), progress.minutesElapsed());
  if (to_run > 0 && wall_s > 0.0)
    std::fprintf(stderr, ", worker processes alive %.1f %% of %d x the run", 100.0 * worker_seconds / (slots * wall_s),
                 static_cast<int>(slots));
  std::fprintf(stderr, ")\n");
  return progress.failed() > 0 ? 1 : 0;
}

}  // namespace docksight::cli
