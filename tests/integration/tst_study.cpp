// docksight-cli study end to end on a tiny plan (short trials, a frame limit in the plan): the
// trial list, shards that partition it, trials that give the same summary whichever process
// runs them, resuming after a lost summary and a killed run's temporary file, the merge and
// its refusals, and merged statistics against the frames the trials kept.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "cli_run.hpp"
#include "docksight/io/csv.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/pose/pose_error_statistics.hpp"
#include "docksight/study/trial_error_cells.hpp"
#include "docksight/units.hpp"

using docksight::fixtures::runCli;

namespace {

// Eight trials of 110 frames in deep water (the tracker acquires after about 9 s): two start
// ranges, no model error and the careful budget, two seeds.
const char* kTinyPlan = R"({
  "name": "tiny", "design": "grid", "seeds": [1, 2], "frames": 110, "range_bin_m": 1.0,
  "factors": {"start_range_m": [8.0, 9.0], "approach_speed_mps": [0.3], "depth_m": [20], "error_budget": ["none", "careful"]}
})";

QString writePlan(const QString& directory, const char* name, const QByteArray& text) {
  const QString path = directory + "/" + name;
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return {};
  file.write(text);
  return path;
}

QJsonObject readJson(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(file.readAll()).object();
}

QStringList summariesIn(const QString& study) {
  QStringList found;
  for (const QString& trial : QDir(study + "/trials").entryList(QDir::Dirs | QDir::NoDotAndDotDot))
    if (QFile::exists(study + "/trials/" + trial + "/summary.json")) found << trial;
  return found;
}

std::vector<QJsonObject> listed(const QString& plan, bool seeds_only = false) {
  QStringList arguments{"study", "--plan", plan, "--list"};
  if (seeds_only) arguments << "--seeds-only";
  const auto run = runCli(arguments);
  std::vector<QJsonObject> lines;
  if (!run.exited || run.exit_code != 0) return lines;
  for (const QByteArray& line : run.out.trimmed().split('\n')) lines.push_back(QJsonDocument::fromJson(line).object());
  return lines;
}

}  // namespace

class TestStudy : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir work_;
  QString plan_;

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(work_.isValid());
    plan_ = writePlan(work_.path(), "tiny.json", kTinyPlan);
    QVERIFY(!plan_.isEmpty());
  }

  void listsTheTrials() {
    const auto lines = listed(plan_);
    QCOMPARE(lines.size(), std::size_t(8));
    QSet<QString> ids;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      QCOMPARE(lines[i].value("index").toInt(), static_cast<int>(i));
      QVERIFY(lines[i].value("settings").toObject().contains("error_budget"));
      ids.insert(lines[i].value("id").toString());
    }
    QCOMPARE(ids.size(), 8);
    const auto seeds = listed(plan_, true);
    QCOMPARE(seeds.size(), std::size_t(8));
    QVERIFY(!seeds[0].contains("settings"));
    QCOMPARE(seeds[1].value("seed").toInt(), 2);
  }

  void refusesBadOptions_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message");
    QTest::newRow("no plan") << QStringList{"study", "--out", "x"} << "--plan plan.json is required";
    QTest::newRow("no out") << QStringList{"study", "--plan", "p.json"} << "--out DIR";
    QTest::newRow("bad shard") << QStringList{"study", "--plan", "p.json", "--out", "x", "--shard", "3/3"} << "--shard '3/3'";
    QTest::newRow("shard and workers") << QStringList{"study", "--plan", "p.json", "--out", "x", "--shard", "0/2", "--workers", "2"}
                                       << "--shard and --workers exclude each other";
    QTest::newRow("bad workers") << QStringList{"study", "--plan", "p.json", "--out", "x", "--workers", "0"} << "--workers '0'";
    QTest::newRow("merge and plan") << QStringList{"study", "--merge", "x", "--plan", "p.json"}
                                    << "--merge and --plan exclude each other";
    QTest::newRow("missing plan file") << QStringList{"study", "--plan", "/nonexistent/p.json", "--list"}
                                       << "/nonexistent/p.json";
  }

  void refusesBadOptions() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, message);
    const auto run = runCli(arguments, work_.path());
    QVERIFY(run.exited);
    QCOMPARE(run.exit_code, 2);
    QVERIFY2(run.err.contains(message.toUtf8()), run.err.constData());
  }

  // Shards run their own trials and no other; together they run each once.
  void shardsPartitionTheTrials() {
    const QString study = work_.path() + "/sharded";
    const auto trials = listed(plan_);
    QStringList expected_after_first;
    for (const QJsonObject& trial : trials)
      if (trial.value("index").toInt() % 3 == 0) expected_after_first << trial.value("id").toString();
    auto run = runCli({"study", "--plan", plan_, "--out", study, "--shard", "0/3"});
    QVERIFY2(run.exited && run.exit_code == 0, run.err.constData());
    QStringList found = summariesIn(study);
    found.sort();
    expected_after_first.sort();
    QCOMPARE(found, expected_after_first);
    for (const char* shard : {"1/3", "2/3"}) {
      run = runCli({"study", "--plan", plan_, "--out", study, "--shard", shard});
      QVERIFY2(run.exited && run.exit_code == 0, run.err.constData());
    }
    QCOMPARE(summariesIn(study).size(), 8);
    QVERIFY(QFile::exists(study + "/plan.json"));
  }

  // Worker processes of the local runner give the summaries the shards gave: bit for bit,
  // latency apart.
  void trialsAreDeterministic() {
    const QString study = work_.path() + "/local";
    const auto run = runCli({"study", "--plan", plan_, "--out", study, "--workers", "2"});
    QVERIFY2(run.exited && run.exit_code == 0, run.err.constData());
    QVERIFY2(run.err.contains("study: 8/8 trials done"), run.err.constData());
    QCOMPARE(summariesIn(study).size(), 8);
    for (const QString& trial : summariesIn(study)) {
      const QJsonObject a = readJson(study + "/trials/" + trial + "/summary.json");
      const QJsonObject b = readJson(work_.path() + "/sharded/trials/" + trial + "/summary.json");
      QCOMPARE(a.value("trial"), b.value("trial"));
      QCOMPARE(a.value("result"), b.value("result"));
      QCOMPARE(a.value("plan_hash"), b.value("plan_hash"));
      QVERIFY(a.value("latency").toObject().value("p95_us").toDouble() > 0.0);
      QCOMPARE(a.value("result").toObject().value("frames").toInt(), 110);
    }
    // Something was measured: poses, errors in cells.
    int valid_poses = 0, cells = 0;
    for (const QString& trial : summariesIn(study)) {
      const QJsonObject result = readJson(study + "/trials/" + trial + "/summary.json").value("result").toObject();
      valid_poses += result.value("valid_poses").toInt();
      cells += static_cast<int>(result.value("cells").toArray().size());
    }
    QVERIFY2(valid_poses > 40, qPrintable(QString::number(valid_poses)));
    QVERIFY(cells > 4);
  }

  // A lost summary and a killed run's temporary file: the re-run runs that one trial again and
  // every trial is counted once.
  void resumesAfterALostTrial() {
    const QString study = work_.path() + "/local";
    const QStringList trials = summariesIn(study);
    QVERIFY(QFile::remove(study + "/trials/" + trials[2] + "/summary.json"));
    QFile stray(study + "/trials/" + trials[2] + "/summary.json.Xa81kq");
    QVERIFY(stray.open(QIODevice::WriteOnly));
    stray.write("{\"format\": \"docksight-study-tri");  // a half-written file
    stray.close();
    const auto run = runCli({"study", "--plan", plan_, "--out", study, "--workers", "2"});
    QVERIFY2(run.exited && run.exit_code == 0, run.err.constData());
    QVERIFY2(run.err.contains("1 to run"), run.err.constData());
    QVERIFY2(run.err.contains("(7 before this run)"), run.err.constData());
    QCOMPARE(summariesIn(study).size(), 8);
    const QJsonObject redone = readJson(study + "/trials/" + trials[2] + "/summary.json");
    const QJsonObject sharded = readJson(work_.path() + "/sharded/trials/" + trials[2] + "/summary.json");
    QCOMPARE(redone.value("result"), sharded.value("result"));
    const auto merge = runCli({"study", "--merge", study});
    QVERIFY2(merge.exited && merge.exit_code == 0, merge.err.constData());
    const QJsonObject model = readJson(study + "/error_model.json");
    QCOMPARE(model.value("trials_merged").toInt(), 8);
    QVERIFY(model.value("trials_missing").toArray().isEmpty());
    // Each trial's frames counted once: the cells' frames add up to the trials' valid poses.
    qint64 valid = 0, counted = 0;
    for (const QString& trial : summariesIn(study))
      valid += readJson(study + "/trials/" + trial + "/summary.json").value("result").toObject().value("valid_poses").toInteger();
    for (const QJsonValue& cell : model.value("cells").toArray()) counted += cell.toObject().value("frame_count").toInteger();
    QCOMPARE(counted, valid);
  }

  void mergeWritesTheModel() {
    const QString study = work_.path() + "/local";
    const QJsonObject model = readJson(study + "/error_model.json");
    QCOMPARE(model.value("format").toString(), QString("docksight-error-model/1"));
    QCOMPARE(model.value("condition_factors").toArray(), (QJsonArray{"approach_speed_mps", "depth_m", "error_budget"}));
    QCOMPARE(model.value("conditions").toArray().size(), 2);
    QFile csv(study + "/error_model.csv");
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QByteArray header = csv.readLine();
    QVERIFY2(header.startsWith("approach_speed_mps,depth_m,error_budget,range_bin_low_m,range_bin_high_m,led_count,trial_count,"
                               "frame_count,range_pct_bias,"),
             header.constData());
    QFile coverage(study + "/coverage.csv");
    QVERIFY(coverage.open(QIODevice::ReadOnly));
    QVERIFY(coverage.readLine().contains("first_pose_range_m_mean"));
    QCOMPARE(coverage.readAll().count('\n'), 2);
    for (const char* plot : {"/plots/condition-00.png", "/plots/condition-01.png"}) {
      const cv::Mat image = cv::imread((study + plot).toStdString());
      QVERIFY2(!image.empty(), plot);
      QVERIFY(image.cols > 500 && image.rows > 500);
    }
  }

  void mergeRefusesAnotherPlansSummaries() {
    const QString study = work_.path() + "/local";
    const QString other_plan = writePlan(work_.path(), "other.json",
                                         QByteArray(kTinyPlan).replace("\"tiny\"", "\"other\""));
    // Running another plan into the directory is refused.
    auto run = runCli({"study", "--plan", other_plan, "--out", study, "--shard", "0/1"});
    QCOMPARE(run.exit_code, 2);
    QVERIFY2(run.err.contains("holds the study of another plan ('tiny'"), run.err.constData());
    // A summary of another plan slipped in is named by the merge.
    const QString other_study = work_.path() + "/other";
    run = runCli({"study", "--plan", other_plan, "--out", other_study, "--trial", "0"});
    QVERIFY2(run.exited && run.exit_code == 0, run.err.constData());
    const QString trial = summariesIn(study).front();
    QVERIFY(QFile::remove(study + "/trials/" + trial + "/summary.json"));
    QVERIFY(QFile::copy(other_study + "/trials/" + trial + "/summary.json", study + "/trials/" + trial + "/summary.json"));
    run = runCli({"study", "--merge", study});
    QCOMPARE(run.exit_code, 1);
    QVERIFY2(run.err.contains("holds summaries of another plan") && run.err.contains("plan 'other'") &&
                 run.err.contains(trial.toUtf8()),
             run.err.constData());
  }

  // The merged cells against statistics recomputed from the frames two trials kept
  // (results.csv and truth.csv): equal to the precision those files print.
  void mergedStatisticsMatchTheFrames() {
    const QString plan = writePlan(work_.path(), "kept.json", R"({
      "name": "kept", "design": "grid", "seeds": [1, 2], "frames": 130, "range_bin_m": 1.0,
      "factors": {"start_range_m": [9.0], "approach_speed_mps": [0.3], "depth_m": [20], "error_budget": ["careful"]}})");
    const QString study = work_.path() + "/kept";
    auto run = runCli({"study", "--plan", plan, "--out", study, "--workers", "2", "--keep-frames"});
    QVERIFY2(run.exited && run.exit_code == 0, run.err.constData());
    run = runCli({"study", "--merge", study});
    QVERIFY2(run.exited && run.exit_code == 0, run.err.constData());
    auto uuv = docksight::core::loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json");
    QVERIFY(uuv);
    std::map<std::pair<double, int>, std::vector<docksight::core::StudyErrors>> frames;  // (bin low, LEDs)
    for (const QString& trial : summariesIn(study)) {
      const std::string dir = (study + "/trials/" + trial).toStdString();
      auto truth = docksight::core::readTruthCsv(dir + "/truth.csv", uuv.value());
      QVERIFY2(truth, truth ? "" : truth.error().c_str());
      auto table = docksight::core::readCsv(dir + "/results.csv");
      QVERIFY2(table, table ? "" : table.error().c_str());
      QCOMPARE(table->rows.size(), truth->size());
      docksight::core::PoseErrorStatistics statistics;
      for (std::size_t row = 0; row < table->rows.size(); ++row) {
        const auto text = [&](const char* name) { return table->rows[row].at(static_cast<std::size_t>(table->columnIndex(name))); };
        const auto field = [&](const char* name) { return docksight::core::parseCsvNumber(text(name)).value_or(std::nan("")); };
        docksight::core::PoseSolution solution;
        solution.valid = text("pose_valid") == "1" && text("homing_only") == "0";
        solution.n_leds = static_cast<int>(field("n_leds"));
        if (solution.valid) {
          solution.pose.position_m = Eigen::Vector3d(field("meas_x_m"), field("meas_y_m"), field("meas_z_m"));
          solution.pose.roll_rad = docksight::core::degToRad(field("meas_roll_deg"));
          solution.pose.pitch_rad = docksight::core::degToRad(field("meas_pitch_deg"));
          solution.pose.yaw_rad = docksight::core::degToRad(field("meas_yaw_deg"));
        }
        statistics.add(truth->at(row).second.pose, solution);
      }
      for (const auto& sample : statistics.samples())
        frames[{std::floor(sample.true_range_m), docksight::core::ledCountClass(sample.n_leds)}].push_back(
            docksight::core::studyErrorsOf(sample));
    }
    const QJsonObject model = readJson(study + "/error_model.json");
    const QJsonArray cells = model.value("cells").toArray();
    QVERIFY(cells.size() >= 3);
    QCOMPARE(static_cast<std::size_t>(cells.size()), frames.size());
    for (const QJsonValue& value : cells) {
      const QJsonObject cell = value.toObject();
      const auto& errors = frames[{cell.value("range_bin_low_m").toDouble(), cell.value("led_count").toInt()}];
      QCOMPARE(cell.value("frame_count").toInt(), static_cast<int>(errors.size()));
      QCOMPARE(cell.value("trial_count").toInt() <= 2, true);
      for (std::size_t q = 0; q < docksight::core::kStudyQuantities; ++q) {
        double mean = 0.0, ss = 0.0;
        for (const auto& e : errors) mean += e[q] / static_cast<double>(errors.size());
        for (const auto& e : errors) ss += (e[q] - mean) * (e[q] - mean);
        const double std_dev = errors.size() > 1 ? std::sqrt(ss / static_cast<double>(errors.size() - 1)) : 0.0;
        const QJsonObject got = cell.value("errors").toObject().value(docksight::core::kStudyQuantityNames[q]).toObject();
        // results.csv prints 0.1 mm and 0.001 deg: the recomputed errors carry that rounding.
        QVERIFY2(std::abs(got.value("bias").toDouble() - mean) < 2e-3,
                 qPrintable(QString("%1 bias %2 vs %3").arg(docksight::core::kStudyQuantityNames[q]).arg(got.value("bias").toDouble()).arg(mean)));
        QVERIFY2(std::abs(got.value("std").toDouble() - std_dev) < 2e-3 + 1e-3 * std_dev,
                 qPrintable(QString("%1 std %2 vs %3").arg(docksight::core::kStudyQuantityNames[q]).arg(got.value("std").toDouble()).arg(std_dev)));
      }
    }
  }
};

QTEST_GUILESS_MAIN(TestStudy)
#include "tst_study.moc"
