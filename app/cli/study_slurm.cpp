#include "study_slurm.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QSaveFile>
#include <QStandardPaths>
#include <QThread>

#include "docksight/plugin_registry.hpp"
#include "study_slurm_script.hpp"

namespace docksight::cli {

namespace {

constexpr int kSbatchTimeout_ms = 120000;
constexpr int kQueryTimeout_ms = 60000;
// How often --wait asks squeue: often enough that a short study is not held up, rarely
// enough for a busy controller.
constexpr int kQueuePollInterval_ms = 2000;
// How long --wait tolerates a controller that does not answer before giving up.
constexpr int kControllerSilenceLimit_ms = 120000;

struct ProgramRun final {
  bool started = false;
  bool finished = false;
  int exit_code = -1;
  QString out;
  QString err;
};

ProgramRun runProgram(const QString& program, const QStringList& arguments, int timeout_ms) {
  QProcess process;
  process.start(program, arguments);  // inherits the environment: SLURM_CONF names the cluster
  ProgramRun run;
  run.started = process.waitForStarted(timeout_ms);
  if (!run.started) return run;
  run.finished = process.waitForFinished(timeout_ms);
  if (!run.finished) {
    process.kill();
    process.waitForFinished(5000);
  }
  run.exit_code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
  run.out = QString::fromLocal8Bit(process.readAllStandardOutput());
  run.err = QString::fromLocal8Bit(process.readAllStandardError()).trimmed();
  return run;
}

// Slurm's tools, found on PATH as a shell would.
core::Result<QString> slurmProgram(const char* name) {
  const QString path = QStandardPaths::findExecutable(QString::fromLatin1(name));
  if (path.isEmpty())
    return core::Status::error(std::string(name) +
                               " is not on PATH: run on a machine that can submit to the Slurm cluster (a login "
                               "node), or install Slurm's client tools (Debian: slurm-client)");
  return path;
}

std::optional<int> positiveOption(const QCommandLineParser& parser, const char* name, std::string& error) {
  if (!parser.isSet(name)) return std::nullopt;
  bool ok = false;
  const int value = parser.value(name).toInt(&ok);
  if (!ok || value < 1) {
    error = std::string("--") + name + " must be a whole number of 1 or more, not '" +
            parser.value(name).toStdString() + "'";
    return std::nullopt;
  }
  return value;
}

std::string jobNameFor(const std::string& plan_name) {
  std::string name = "docksight-study";
  if (!plan_name.empty()) name += "-";
  for (char c : plan_name)
    name += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return name;
}

core::Status writeScript(const QString& path, const std::string& text) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    return core::Status::error("cannot write " + path.toStdString() + ": " + file.errorString().toStdString());
  file.write(text.data(), static_cast<qint64>(text.size()));
  if (!file.commit())
    return core::Status::error("cannot write " + path.toStdString() + ": " + file.errorString().toStdString());
  QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner |
                                  QFileDevice::ReadGroup | QFileDevice::ExeGroup | QFileDevice::ReadOther |
                                  QFileDevice::ExeOther);
  return core::Status::ok();
}

// "12" from sbatch --parsable's "12" or "12;cluster".
std::optional<QString> parsableJobId(const QString& out) {
  const QString id = out.trimmed().section(';', 0, 0).trimmed();
  bool ok = false;
  id.toULongLong(&ok);
  if (!ok) return std::nullopt;
  return id;
}

// The array's tasks still in the queue, by state ("PENDING" -> 3), or why squeue could not say.
// An empty map: none left. squeue forgets a job soon after it ends and then calls its id
// invalid, which also means none left.
core::Result<std::map<QString, int>> queuedTasks(const QString& squeue, const QString& job_id) {
  const ProgramRun run = runProgram(squeue, {"-h", "-r", "-j", job_id, "-o", "%T"}, kQueryTimeout_ms);
  if (!run.started) return core::Status::error("squeue did not start");
  if (run.exit_code != 0) {
    if (run.err.contains("Invalid job id", Qt::CaseInsensitive)) return std::map<QString, int>{};
    return core::Status::error("squeue failed: " + (run.err.isEmpty() ? std::string("no message") : run.err.toStdString()));
  }
  std::map<QString, int> states;
  for (const QString& line : run.out.split('\n', Qt::SkipEmptyParts)) ++states[line.trimmed()];
  return states;
}

QString describeStates(const std::map<QString, int>& states) {
  QStringList parts;
  for (const auto& [state, count] : states) parts << QString("%1 %2").arg(count).arg(state.toLower());
  return parts.join(", ");
}

struct TaskOutcome final {
  QString task;
  QString state;
  QString exit_code;
};

// Each array task's final state from scontrol (Slurm keeps ended jobs for MinJobAge, 300 s by
// default; without accounting there is no other record).
core::Result<std::vector<TaskOutcome>> taskOutcomes(const QString& job_id) {
  auto scontrol = slurmProgram("scontrol");
  if (!scontrol) return scontrol.status();
  const ProgramRun run = runProgram(scontrol.value(), {"show", "job", job_id, "-o"}, kQueryTimeout_ms);
  if (!run.started || run.exit_code != 0)
    return core::Status::error("scontrol show job " + job_id.toStdString() + " failed: " + run.err.toStdString());
  std::vector<TaskOutcome> outcomes;
  for (const QString& line : run.out.split('\n', Qt::SkipEmptyParts)) {
    TaskOutcome outcome;
    for (const QString& field : line.split(' ', Qt::SkipEmptyParts)) {
      if (field.startsWith("ArrayTaskId=")) outcome.task = field.mid(12);
      if (field.startsWith("JobState=")) outcome.state = field.mid(9);
      if (field.startsWith("ExitCode=")) outcome.exit_code = field.mid(9);
    }
    if (!outcome.state.isEmpty()) outcomes.push_back(outcome);
  }
  return outcomes;
}

int waitForArray(const QString& job_id, const QString& log_directory) {
  auto squeue = slurmProgram("squeue");
  if (!squeue) {
    std::fprintf(stderr, "study --slurm --wait: %s\n", squeue.error().c_str());
    return 1;
  }
  QString last_report;
  int silent_ms = 0;
  for (;;) {
    auto states = queuedTasks(squeue.value(), job_id);
    if (!states) {
      silent_ms += kQueuePollInterval_ms;
      if (silent_ms >= kControllerSilenceLimit_ms) {
        std::fprintf(stderr, "study --slurm --wait: gave up on job %s: %s\n", qPrintable(job_id), states.error().c_str());
        return 1;
      }
    } else {
      silent_ms = 0;
      if (states->empty()) break;
      const QString report = describeStates(states.value());
      if (report != last_report) {
        std::fprintf(stderr, "study --slurm: job %s: %s\n", qPrintable(job_id), qPrintable(report));
        last_report = report;
      }
    }
    QThread::msleep(kQueuePollInterval_ms);
  }
  auto outcomes = taskOutcomes(job_id);
  if (!outcomes) {
    std::printf("study --slurm: job %s has left the queue; its tasks' exit states are unknown (%s): check %s\n",
                qPrintable(job_id), outcomes.error().c_str(), qPrintable(log_directory));
    return 0;
  }
  QStringList failed;
  for (const TaskOutcome& outcome : outcomes.value())
    if (outcome.state != "COMPLETED")
      failed << QString("task %1 %2 (exit %3): %4/task-%1-job-%5.err")
                    .arg(outcome.task, outcome.state, outcome.exit_code, log_directory, job_id);
  if (!failed.isEmpty()) {
    std::fprintf(stderr, "study --slurm: job %s: %lld of %zu tasks did not complete:\n  %s\n", qPrintable(job_id),
                 static_cast<long long>(failed.size()), outcomes->size(), qPrintable(failed.join("\n  ")));
    return 1;
  }
  std::printf("study --slurm: job %s: all %zu tasks completed\n", qPrintable(job_id), outcomes->size());
  return 0;
}

}  // namespace

void addSlurmStudyOptions(QCommandLineParser& parser) {
  parser.addOption({"slurm", "Submit the study to Slurm as a job array (sbatch) instead of running it here."});
  parser.addOption({"partition", "With --slurm: the Slurm partition to run in (default: the cluster's default).",
                    "name"});
  parser.addOption({"array-max", "With --slurm: at most K array tasks running at once (default: no limit).", "K"});
  parser.addOption({"shards", "With --slurm: the number of array tasks, each running every N-th trial (default: one "
                    "task per trial, at most 1000).", "N"});
  parser.addOption({"wait", "With --slurm: wait until every array task has finished."});
}

core::Result<SlurmStudyOptions> slurmStudyOptionsFrom(const QCommandLineParser& parser) {
  SlurmStudyOptions options;
  options.submit = parser.isSet("slurm");
  if (!options.submit) {
    for (const char* name : {"partition", "array-max", "shards", "wait"})
      if (parser.isSet(name)) return core::Status::error(std::string("--") + name + " needs --slurm");
    return options;
  }
  std::string error;
  options.array_max = positiveOption(parser, "array-max", error);
  if (!error.empty()) return core::Status::error(error);
  options.shards = positiveOption(parser, "shards", error);
  if (!error.empty()) return core::Status::error(error);
  if (parser.isSet("partition")) {
    const std::string partition = parser.value("partition").trimmed().toStdString();
    if (partition.empty()) return core::Status::error("--partition needs a partition name");
    options.partition = partition;
  }
  options.wait = parser.isSet("wait");
  return options;
}

int submitSlurmStudy(const SlurmStudyOptions& options, const SlurmStudySubmission& submission) {
  if (submission.trial_count == 0) {
    std::fprintf(stderr, "study --slurm: %s has no trials to run\n", submission.plan_path.c_str());
    return 2;
  }
  const int shards = options.shards.value_or(
      static_cast<int>(std::min<std::size_t>(submission.trial_count, kSlurmDefaultMaxArrayTasks)));
  if (static_cast<std::size_t>(shards) > submission.trial_count)
    std::fprintf(stderr, "study --slurm: --shards %d is more than the plan's %zu trials: %zu tasks will find nothing to do\n",
                 shards, submission.trial_count, static_cast<std::size_t>(shards) - submission.trial_count);

  const QString out_directory = QFileInfo(QString::fromStdString(submission.out_directory)).absoluteFilePath();
  const QString log_directory = QDir(out_directory).filePath("slurm");
  if (!QDir().mkpath(log_directory)) {
    std::fprintf(stderr, "study --slurm: cannot create %s\n", qPrintable(log_directory));
    return 1;
  }
  SlurmStudyScript script;
  script.job_name = jobNameFor(submission.plan_name);
  script.docksight_cli = QCoreApplication::applicationFilePath().toStdString();
  script.plugin_directory = QFileInfo(QString::fromStdString(core::PluginRegistry::defaultPluginDirectory()))
                                .absoluteFilePath()
                                .toStdString();
  script.plan_path = QFileInfo(QString::fromStdString(submission.plan_path)).absoluteFilePath().toStdString();
  script.out_directory = out_directory.toStdString();
  script.log_directory = log_directory.toStdString();
  script.shards = shards;
  script.array_max = options.array_max;
  script.partition = options.partition;
  script.task_arguments = submission.task_arguments;
  auto text = slurmStudyScriptText(script);
  if (!text) {
    std::fprintf(stderr, "study --slurm: %s\n", text.error().c_str());
    return 2;
  }
  const QString script_path = QDir(log_directory).filePath("study.sbatch");
  if (auto status = writeScript(script_path, text.value()); !status) {
    std::fprintf(stderr, "study --slurm: %s\n", status.message().c_str());
    return 1;
  }

  auto sbatch = slurmProgram("sbatch");
  if (!sbatch) {
    std::fprintf(stderr, "study --slurm: %s (the batch script is written: %s)\n", sbatch.error().c_str(),
                 qPrintable(script_path));
    return 1;
  }
  const ProgramRun run = runProgram(sbatch.value(), {"--parsable", script_path}, kSbatchTimeout_ms);
  if (!run.started || !run.finished || run.exit_code != 0) {
    const char* why = !run.started ? "did not start" : !run.finished ? "did not answer in time" : "refused the job";
    std::fprintf(stderr, "study --slurm: sbatch %s (%s)%s%s\n", why, qPrintable(script_path),
                 run.err.isEmpty() ? "" : ":\n", qPrintable(run.err));
    return 1;
  }
  const auto job_id = parsableJobId(run.out);
  if (!job_id) {
    std::fprintf(stderr, "study --slurm: sbatch answered '%s', not a job id\n", qPrintable(run.out.trimmed()));
    return 1;
  }
  std::printf("study --slurm: submitted job array %s: %d tasks%s, script %s\n", qPrintable(*job_id), shards,
              options.array_max ? qPrintable(QString(", at most %1 at once").arg(*options.array_max)) : "",
              qPrintable(script_path));
  std::printf("  follow:  squeue -j %s\n", qPrintable(*job_id));
  std::printf("  logs:    %s/task-<I>-job-%s.out and .err\n", qPrintable(log_directory), qPrintable(*job_id));
  std::printf("  cancel:  scancel %s\n", qPrintable(*job_id));
  std::printf("  merge:   %s study --merge %s\n", qPrintable(QCoreApplication::applicationFilePath()),
              qPrintable(out_directory));
  std::fflush(stdout);
  if (!options.wait) return 0;
  return waitForArray(*job_id, log_directory);
}

}  // namespace docksight::cli
