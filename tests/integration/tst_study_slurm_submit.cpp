// docksight-cli study --slurm against stand-in Slurm tools (shell scripts named sbatch, squeue
// and scontrol on PATH): the batch script it writes, what it hands sbatch, what it prints, its
// errors, and --wait following the queue. The real cluster is tested by study_slurm.sh.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

const QString kPlan = QStringLiteral(DOCKSIGHT_SOURCE_DIR "/tests/fixtures/studies/slurm20.json");
constexpr int kPlanTrials = 20;

struct Run {
  bool exited = false;
  int exit_code = -1;
  QString out;
  QString err;
};

Run runCliWithPath(const QStringList& arguments, const QString& path, const QProcessEnvironment& extra = {}) {
  QProcess process;
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.insert("PATH", path);
  for (const QString& key : extra.keys()) environment.insert(key, extra.value(key));
  process.setProcessEnvironment(environment);
  process.start(DOCKSIGHT_BINARY_DIR "/bin/docksight-cli", arguments);
  Run run;
  if (!process.waitForFinished(120000)) {
    process.kill();
    process.waitForFinished();
    return run;
  }
  run.exited = process.exitStatus() == QProcess::NormalExit;
  run.exit_code = run.exited ? process.exitCode() : -1;
  run.out = QString::fromLocal8Bit(process.readAllStandardOutput());
  run.err = QString::fromLocal8Bit(process.readAllStandardError());
  return run;
}

void writeTool(const QString& path, const QString& body) {
  QFile file(path);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write(("#!/bin/bash\n" + body).toUtf8());
  file.close();
  QVERIFY(file.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner));
}

QString readText(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(file.readAll());
}

}  // namespace

class TestStudySlurmSubmit : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir work_;
  QString tools_;  // the stand-in Slurm tools
  QString empty_;  // a PATH with no Slurm at all

  QStringList studyArguments(const QString& out) const { return {"study", "--plan", kPlan, "--out", out}; }

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(work_.isValid());
    tools_ = work_.filePath("tools");
    empty_ = work_.filePath("empty");
    QVERIFY(QDir().mkpath(tools_));
    QVERIFY(QDir().mkpath(empty_));
  }

  void init() {
    QDir(tools_).removeRecursively();
    QVERIFY(QDir().mkpath(tools_));
  }

  void writesTheScriptAndSubmitsIt() {
    // sbatch records its arguments and the SLURM_CONF it was given, and accepts the job.
    writeTool(tools_ + "/sbatch", "printf '%s\\n' \"$@\" > \"$0.args\"\nprintf '%s' \"$SLURM_CONF\" > \"$0.conf\"\n"
                                  "echo '4242;cluster-a'\n");
    const QString out = work_.filePath("submitted");
    QProcessEnvironment extra;
    extra.insert("SLURM_CONF", "/somewhere/slurm.conf");
    const Run run = runCliWithPath(studyArguments(out) << "--slurm" << "--array-max" << "3" << "--partition" << "short",
                                   tools_, extra);
    QVERIFY2(run.exited && run.exit_code == 0, qPrintable(run.err));
    QVERIFY2(run.out.contains("submitted job array 4242: 20 tasks, at most 3 at once"), qPrintable(run.out));
    QVERIFY(run.out.contains("squeue -j 4242"));
    QVERIFY(run.out.contains("study --merge " + QDir(out).absolutePath()));

    const QString script_path = out + "/slurm/study.sbatch";
    QCOMPARE(readText(tools_ + "/sbatch.args"), "--parsable\n" + script_path + "\n");
    QCOMPARE(readText(tools_ + "/sbatch.conf"), QString("/somewhere/slurm.conf"));
    QVERIFY(QFileInfo(script_path).isExecutable());

    const QString script = readText(script_path);
    QVERIFY(script.startsWith("#!/bin/bash\n"));
    QVERIFY(script.contains("\n#SBATCH --array=0-19%3\n"));
    QVERIFY(script.contains("\n#SBATCH --partition=short\n"));
    QVERIFY(script.contains("\n#SBATCH --job-name=docksight-study-slurm20\n"));
    QVERIFY(script.contains("\n#SBATCH --chdir=" + QDir(out).absolutePath() + "\n"));
    QVERIFY(script.contains("\n#SBATCH --output=" + QDir(out).absolutePath() + "/slurm/task-%a-job-%A.out\n"));
    QVERIFY(script.contains("\n#SBATCH --error=" + QDir(out).absolutePath() + "/slurm/task-%a-job-%A.err\n"));
    QVERIFY(script.contains("docksight_cli='" + QFileInfo(DOCKSIGHT_BINARY_DIR "/bin/docksight-cli").canonicalFilePath() +
                            "'\n"));
    QVERIFY(script.contains("plugin_directory='"));
    QVERIFY(script.contains("plan='" + kPlan + "'\n"));
    QVERIFY(script.contains("--shard \"$SLURM_ARRAY_TASK_ID/20\""));
    QVERIFY(script.contains("study --plan \"$plan\" --out \"$study_directory\""));
  }

  void shardsChoosesTheArraySize() {
    writeTool(tools_ + "/sbatch", "echo 7\n");
    const QString out = work_.filePath("sharded");
    const Run run = runCliWithPath(studyArguments(out) << "--slurm" << "--shards" << "6", tools_);
    QVERIFY2(run.exited && run.exit_code == 0, qPrintable(run.err));
    QVERIFY2(run.out.contains("submitted job array 7: 6 tasks, script"), qPrintable(run.out));
    const QString script = readText(out + "/slurm/study.sbatch");
    QVERIFY(script.contains("\n#SBATCH --array=0-5\n"));
    QVERIFY(script.contains("--shard \"$SLURM_ARRAY_TASK_ID/6\""));
    QVERIFY(!script.contains("--partition"));
  }

  // The script is for sbatch: run by hand it says so instead of running shard "/20".
  void theScriptRefusesToRunOutsideSlurm() {
    writeTool(tools_ + "/sbatch", "echo 8\n");
    const QString out = work_.filePath("by-hand");
    QVERIFY(runCliWithPath(studyArguments(out) << "--slurm", tools_).exit_code == 0);
    QProcess bash;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.remove("SLURM_ARRAY_TASK_ID");
    bash.setProcessEnvironment(environment);
    bash.start("/bin/bash", {out + "/slurm/study.sbatch"});
    QVERIFY(bash.waitForFinished(30000));
    QCOMPARE(bash.exitCode(), 2);
    QVERIFY(QString::fromLocal8Bit(bash.readAllStandardError()).contains("run this script with sbatch"));
  }

  void sbatchMissing() {
    const QString out = work_.filePath("no-sbatch");
    const Run run = runCliWithPath(studyArguments(out) << "--slurm", empty_);
    QVERIFY(run.exited);
    QCOMPARE(run.exit_code, 1);
    QVERIFY2(run.err.contains("sbatch is not on PATH"), qPrintable(run.err));
    QVERIFY2(run.err.contains(out + "/slurm/study.sbatch"), qPrintable(run.err));
    QVERIFY(QFile::exists(out + "/slurm/study.sbatch"));
  }

  void submissionRefused() {
    writeTool(tools_ + "/sbatch",
              "echo 'sbatch: error: Batch job submission failed: Invalid partition name specified' >&2\nexit 1\n");
    const Run run = runCliWithPath(studyArguments(work_.filePath("refused")) << "--slurm" << "--partition" << "nope",
                                   tools_);
    QVERIFY(run.exited);
    QCOMPARE(run.exit_code, 1);
    QVERIFY2(run.err.contains("sbatch refused the job"), qPrintable(run.err));
    QVERIFY2(run.err.contains("Invalid partition name specified"), qPrintable(run.err));
  }

  void sbatchAnswersNonsense() {
    writeTool(tools_ + "/sbatch", "echo 'Submitted batch job'\n");
    const Run run = runCliWithPath(studyArguments(work_.filePath("nonsense")) << "--slurm", tools_);
    QCOMPARE(run.exit_code, 1);
    QVERIFY2(run.err.contains("not a job id"), qPrintable(run.err));
  }

  void badOptions_data() {
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QString>("message");
    QTest::newRow("array-max 0") << QStringList{"--slurm", "--array-max", "0"} << "--array-max must be a whole number";
    QTest::newRow("shards text") << QStringList{"--slurm", "--shards", "many"} << "--shards must be a whole number";
    QTest::newRow("partition alone") << QStringList{"--partition", "short"} << "--partition needs --slurm";
    QTest::newRow("wait alone") << QStringList{"--wait"} << "--wait needs --slurm";
    QTest::newRow("partition with a blank") << QStringList{"--slurm", "--partition", "a b"} << "the partition 'a b'";
  }

  void badOptions() {
    QFETCH(QStringList, options);
    QFETCH(QString, message);
    writeTool(tools_ + "/sbatch", "echo 9\n");
    const Run run = runCliWithPath(studyArguments(work_.filePath("bad")) << options, tools_);
    QVERIFY(run.exited);
    QCOMPARE(run.exit_code, 2);
    QVERIFY2(run.err.contains(message), qPrintable(run.err));
    QVERIFY(!QFile::exists(tools_ + "/sbatch.args"));
  }

  // --wait asks squeue until the array has left the queue, then scontrol for each task's end.
  void waitFollowsTheQueue_data() {
    QTest::addColumn<QString>("second_task_state");
    QTest::addColumn<int>("exit_code");
    QTest::newRow("all completed") << "COMPLETED" << 0;
    QTest::newRow("one failed") << "FAILED" << 1;
  }

  void waitFollowsTheQueue() {
    QFETCH(QString, second_task_state);
    QFETCH(int, exit_code);
    writeTool(tools_ + "/sbatch", "echo 31\n");
    // Two polls with tasks queued, then none.
    writeTool(tools_ + "/squeue",
              "n=0; [ -f \"$0.count\" ] && read -r n < \"$0.count\"; echo $((n + 1)) > \"$0.count\"\n"
              "if [ \"$n\" -eq 0 ]; then echo RUNNING; echo PENDING; elif [ \"$n\" -eq 1 ]; then echo RUNNING; fi\n");
    writeTool(tools_ + "/scontrol",
              "echo 'JobId=32 ArrayJobId=31 ArrayTaskId=0 JobName=x JobState=COMPLETED Reason=None ExitCode=0:0'\n"
              "echo 'JobId=31 ArrayJobId=31 ArrayTaskId=1 JobName=x JobState=" + second_task_state +
                  " Reason=NonZeroExitCode ExitCode=" + (second_task_state == "FAILED" ? "1:0" : "0:0") + "'\n");
    const QString out = work_.filePath("wait-" + second_task_state);
    const Run run = runCliWithPath(studyArguments(out) << "--slurm" << "--shards" << "2" << "--wait", tools_);
    QVERIFY(run.exited);
    QCOMPARE(run.exit_code, exit_code);
    QVERIFY2(run.err.contains("job 31: 1 pending, 1 running"), qPrintable(run.err));
    QVERIFY2(run.err.contains("job 31: 1 running\n"), qPrintable(run.err));
    QCOMPARE(readText(tools_ + "/squeue.count").trimmed(), QString("3"));
    if (exit_code == 0) {
      QVERIFY2(run.out.contains("job 31: all 2 tasks completed"), qPrintable(run.out));
    } else {
      QVERIFY2(run.err.contains("1 of 2 tasks did not complete"), qPrintable(run.err));
      QVERIFY2(run.err.contains("task 1 FAILED (exit 1:0): " + QDir(out).absolutePath() + "/slurm/task-1-job-31.err"),
               qPrintable(run.err));
    }
  }
};

QTEST_GUILESS_MAIN(TestStudySlurmSubmit)
#include "tst_study_slurm_submit.moc"
