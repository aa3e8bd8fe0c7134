#include "study_local_runner.hpp"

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
};

// The last non-empty line a failed worker wrote: its reason.
std::string lastLine(const QByteArray& text) {
  const QList<QByteArray> lines = text.trimmed().split('\n');
  return lines.isEmpty() ? std::string() : lines.back().trimmed().toStdString();
}

}  // namespace

int runStudyLocally(const core::StudyPlan& plan, const LocalRunRequest& request) {
  std::deque<const core::StudyTrial*> pending;
  std::size_t done_before = 0;
  for (const core::StudyTrial& trial : plan.trials) {
    if (core::trialDone(request.out_directory, trial)) ++done_before;
    else pending.push_back(&trial);
  }
  StudyProgress progress(plan.trials.size(), done_before);
  std::fprintf(stderr, "study: %s: %zu trials, %zu to run with %d worker processes\n", plan.name.c_str(),
               plan.trials.size(), pending.size(), request.workers);
  progress.print();
  const QString program = QCoreApplication::applicationFilePath();
  std::vector<Worker> running;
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
      progress.trialFinished(succeeded);
      progress.print();
      it = running.erase(it);
    }
  }
  progress.finish();
  std::fprintf(stderr, "study: %zu of %zu trials have a summary in %s (%.2f min this run)\n", progress.done(),
               plan.trials.size(), request.out_directory.c_str(), progress.minutesElapsed());
  return progress.failed() > 0 ? 1 : 0;
}

}  // namespace docksight::cli
