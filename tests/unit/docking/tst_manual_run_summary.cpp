// The manual run's summary from synthetic results with truth: time in each tracker state, the
// range error in metres and percent, the angle error spreads, time inside the envelope by truth
// and by the estimate, docking; an empty run and a run without truth give nulls, not errors;
// run_summary.json is written where asked and reads back.
#include <QtTest>

#include <QJsonArray>
#include <QTemporaryDir>
#include <numbers>

#include "docksight/docking/manual_run_summary.hpp"
#include "docksight/io/json_file.hpp"

using namespace docksight::core;

namespace {

constexpr std::int64_t kPeriod_ns = 100'000'000;  // 10 Hz

Pose noseOnAt(double range_m) {
  Pose pose;
  pose.position_m = Eigen::Vector3d(range_m, 0.0, 0.0);
  pose.yaw_rad = std::numbers::pi;
  return pose;
}

FrameResult resultAt(int index, TrackerState state, std::optional<Pose> truth, std::optional<Pose> measured) {
  auto frame = std::make_shared<Frame>();
  frame->sequence = static_cast<std::uint64_t>(index);
  frame->timestamp_ns = index * kPeriod_ns;
  if (truth) {
    auto ground_truth = std::make_shared<GroundTruth>();
    ground_truth->pose = *truth;
    frame->truth = ground_truth;
  }
  FrameResult result;
  result.frame = frame;
  result.sequence = frame->sequence;
  result.timestamp_ns = frame->timestamp_ns;
  result.state = state;
  if (measured) {
    PoseSolution solution;
    solution.valid = true;
    solution.pose = *measured;
    result.measurement = solution;
  }
  return result;
}

bool near(const QJsonValue& value, double expected, double tolerance = 1e-9) {
  return value.isDouble() && std::abs(value.toDouble() - expected) < tolerance;
}

}  // namespace

class TestManualRunSummary final : public QObject {
  Q_OBJECT

  DockingEnvelopeSettings envelope_ = dockingEnvelopeParameterBinder().defaults();

  // 5 frames Initializing with no pose, 5 Acquiring, 50 Tracking: the truth closes from 3.9 m
  // to 1.0 m at 0.1 m a frame and rests there; the estimate reads 2 % long.
  ManualRunSummary approach() const {
    ManualRunSummary summary(envelope_);
    for (int i = 0; i < 60; ++i) {
      const Pose truth = noseOnAt(std::max(10, 39 - i) / 10.0);
      const TrackerState state = i < 5 ? TrackerState::Initializing : i < 10 ? TrackerState::Acquiring : TrackerState::Tracking;
      std::optional<Pose> measured;
      if (i >= 10) {
        measured = truth;
        measured->position_m *= 1.02;
        measured->yaw_rad = wrapAngle(truth.yaw_rad + ((i % 2) ? 0.01 : -0.01));
      }
      summary.add(resultAt(i, state, truth, measured));
    }
    return summary;
  }

 private Q_SLOTS:
  void timeInEachState() {
    const ManualRunSummary summary = approach();
    QCOMPARE(summary.frames(), std::size_t{60});
    QVERIFY(std::abs(*summary.duration_s() - 6.0) < 1e-9);
    QVERIFY(std::abs(summary.timeInState_s(TrackerState::Initializing) - 0.5) < 1e-9);
    QVERIFY(std::abs(summary.timeInState_s(TrackerState::Acquiring) - 0.5) < 1e-9);
    QVERIFY(std::abs(summary.timeInState_s(TrackerState::Tracking) - 5.0) < 1e-9);
    QCOMPARE(summary.timeInState_s(TrackerState::Lost), 0.0);
  }

  void poseErrorAgainstTruth() {
    const ManualRunSummary summary = approach();
    QCOMPARE(summary.validPoses(), std::size_t{50});
    QCOMPARE(summary.framesWithTruth(), std::size_t{60});
    const ErrorStatistics percent = summary.rangeError_pct();
    QCOMPARE(percent.count, std::size_t{50});
    QVERIFY(std::abs(*percent.mean - 2.0) < 1e-9);
    QVERIFY(*percent.std_dev < 1e-9);
    // Frame 10 is the farthest tracked: 2.9 m true, 0.058 m long.
    QVERIFY(std::abs(*summary.rangeError_m().max_abs - 0.058) < 1e-9);
    const QJsonObject json = summary.toJson();
    const QJsonObject error = json.value("pose_error").toObject();
    QCOMPARE(error.value("valid_poses").toInt(), 50);
    QVERIFY(near(error.value("range_error_pct").toObject().value("mean"), 2.0));
    // Yaw alternates +-0.573 deg: the sample standard deviation of 50 such values.
    const double yaw_std = 0.01 * 180.0 / std::numbers::pi * std::sqrt(50.0 / 49.0);
    QVERIFY(near(error.value("std_deg").toObject().value("yaw_deg"), yaw_std, 1e-6));
    QVERIFY(near(error.value("std_deg").toObject().value("bearing_deg"), 0.0));
  }

  // Truth inside from the first frame (3.9 m; 4 m is the far edge) to the end; at <= 1.5 m
  // from frame 24, so docked 2 s later at frame 44. The estimate, 2 % long, is inside only
  // once tracked (frame 10) and reaches 1.5 m a frame later (frame 25): docked at frame 45.
  void envelopeAndDocking() {
    const ManualRunSummary summary = approach();
    QVERIFY(std::abs(summary.truthDwell().insideTotal_s() - 5.9) < 1e-9);
    QVERIFY(summary.truthDwell().docked());
    QVERIFY(std::abs(*summary.dockedAt_s() - 4.4) < 1e-9);
    const QJsonObject json = summary.toJson();
    const QJsonObject docked = json.value("docked").toObject();
    QCOMPARE(docked.value("by_truth").toBool(), true);
    QVERIFY(near(docked.value("at_s"), 4.4));
    QCOMPARE(docked.value("by_estimate").toBool(), true);
    QVERIFY(near(docked.value("estimate_at_s"), 4.5));
    QVERIFY(near(json.value("envelope").toObject().value("inside_by_truth_s"), 5.9));
    QVERIFY(near(json.value("envelope").toObject().value("inside_by_estimate_s"), 4.9));
    QCOMPARE(json.value("envelope").toObject().value("settings").toObject().value("dock_hold_s").toDouble(), 2.0);
  }

  void emptyRunGivesNulls() {
    const ManualRunSummary summary(envelope_);
    const QJsonObject json = summary.toJson();
    QCOMPARE(json.value("format").toString(), QStringLiteral("docksight-run-summary"));
    QCOMPARE(json.value("frames").toInt(), 0);
    QVERIFY(json.value("duration_s").isNull());
    QVERIFY(json.value("time_in_state_s").toObject().value("Tracking").isNull());
    QVERIFY(json.value("pose_error").toObject().value("range_error_m").toObject().value("mean").isNull());
    QVERIFY(json.value("envelope").toObject().value("inside_by_truth_s").isNull());
    QVERIFY(json.value("docked").toObject().value("by_truth").isNull());
    QVERIFY(json.value("docked").toObject().value("at_s").isNull());
  }

  void noTruthNoPosesGivesNullErrors() {
    ManualRunSummary summary(envelope_);
    for (int i = 0; i < 10; ++i) summary.add(resultAt(i, TrackerState::Lost, std::nullopt, std::nullopt));
    const QJsonObject json = summary.toJson();
    QVERIFY(near(json.value("time_in_state_s").toObject().value("Lost"), 1.0));
    QCOMPARE(json.value("pose_error").toObject().value("valid_poses").toInt(), 0);
    QCOMPARE(json.value("pose_error").toObject().value("range_error_pct").toObject().value("count").toInt(), 0);
    QVERIFY(json.value("pose_error").toObject().value("std_deg").toObject().value("roll_deg").isNull());
    QVERIFY(json.value("envelope").toObject().value("inside_by_truth_s").isNull());
    QVERIFY(near(json.value("envelope").toObject().value("inside_by_estimate_s"), 0.0));
    QCOMPARE(json.value("docked").toObject().value("by_estimate").toBool(), false);
    // A result without a frame is counted, not dereferenced.
    FrameResult bare;
    bare.timestamp_ns = 10 * kPeriod_ns;
    summary.add(bare);
    QCOMPARE(summary.frames(), std::size_t{11});
  }

  void savesRunSummaryJson() {
    QTemporaryDir directory;
    QVERIFY(directory.isValid());
    const ManualRunSummary summary = approach();
    const Status saved = summary.save(directory.path().toStdString());
    QVERIFY2(saved, saved.message().c_str());
    auto read = readJsonObject(directory.filePath(QString::fromLatin1(kRunSummaryFileName)).toStdString());
    QVERIFY2(read, read.error().c_str());
    QCOMPARE(read->value("frames").toInt(), 60);
    QCOMPARE(read->value("version").toInt(), kRunSummaryFormatVersion);
    const Status missing = summary.save(directory.filePath("no-such-dir").toStdString());
    QVERIFY(!missing);
    QVERIFY(missing.message().find("not a directory") != std::string::npos);
  }
};

QTEST_GUILESS_MAIN(TestManualRunSummary)
#include "tst_manual_run_summary.moc"
