// The replay's difference readout on synthetic data: a recorded results.csv read back, and the
// per-frame and running differences between new results and recorded ones.
#include <QtTest>

#include <cmath>

#include "docksight/io/recorded_results.hpp"
#include "docksight/io/replay_difference.hpp"
#include "docksight/units.hpp"

using namespace docksight::core;

namespace {

Pose poseAt(double x_m, double y_m, double z_m, double roll_deg, double pitch_deg, double yaw_deg) {
  Pose pose;
  pose.position_m = Eigen::Vector3d(x_m, y_m, z_m);
  pose.roll_rad = degToRad(roll_deg);
  pose.pitch_rad = degToRad(pitch_deg);
  pose.yaw_rad = degToRad(yaw_deg);
  return pose;
}

CsvTable table(const std::string& text) {
  auto parsed = parseCsv(text, "results.csv");
  if (!parsed) qFatal("%s", parsed.error().c_str());
  return parsed.value();
}

}  // namespace

class TestReplayDifference final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void readsRecordedRows() {
    const auto results = RecordedResults::fromTable(
        table("frame,timestamp_s,state,n_leds,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg,latency_us\n"
              "3,0.1,Acquiring,0,nan,nan,nan,nan,nan,nan,12\n"
              "4,0.2,Tracking,5,8.5,0.25,-0.5,1,2,179,11\n"
              "7,0.3,Lost,0,nan,nan,nan,nan,nan,nan,9\n"),
        "results.csv");
    QVERIFY2(results, results.isOk() ? "" : results.error().c_str());
    QCOMPARE(results->size(), std::size_t{3});
    QVERIFY(results->find(5) == nullptr);
    const RecordedFrameResult* tracking = results->find(4);
    QVERIFY(tracking);
    QCOMPARE(tracking->state, std::string("Tracking"));
    QCOMPARE(tracking->timestamp_s, 0.2);
    QVERIFY(tracking->pose);
    QCOMPARE(tracking->pose->position_m.x(), 8.5);
    QVERIFY(std::fabs(radToDeg(tracking->pose->yaw_rad) - 179.0) < 1e-9);
    QVERIFY(!results->find(3)->pose);
    QCOMPARE(results->find(7)->state, std::string("Lost"));
  }

  void refusesBadFiles_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");
    QTest::newRow("no state") << "frame,timestamp_s,x_m\n1,0,0\n" << "frame, timestamp_s and state";
    QTest::newRow("no pose") << "frame,timestamp_s,state\n1,0,Lost\n" << "no column x_m";
    QTest::newRow("frame not whole")
        << "frame,timestamp_s,state,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg\n1.5,0,Lost,0,0,0,0,0,0\n"
        << "row 2: frame '1.5'";
    QTest::newRow("frames go back")
        << "frame,timestamp_s,state,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg\n2,0,Lost,0,0,0,0,0,0\n"
           "1,0,Lost,0,0,0,0,0,0\n"
        << "row 3: frame 1 does not follow frame 2";
  }
  void refusesBadFiles() {
    QFETCH(QString, text);
    QFETCH(QString, message);
    const auto results = RecordedResults::fromTable(table(text.toStdString()), "results.csv");
    QVERIFY(!results);
    QVERIFY2(QString::fromStdString(results.error()).contains(message), results.error().c_str());
    QVERIFY(QString::fromStdString(results.error()).startsWith("results.csv"));
  }

  // Per frame: the position difference in metres, the largest angle difference wrapped across
  // +-180 deg, state agreement; over the run: frames compared, max position, disagreements.
  void differencesOfSyntheticFrames() {
    ReplayDifference difference;
    RecordedFrameResult recorded{10, 1.0, "Tracking", poseAt(8.0, 0.0, 0.0, 0.0, 0.0, 179.0)};
    auto first = difference.add(10, "Tracking", poseAt(8.3, 0.4, 0.0, 2.0, -1.0, -178.0), recorded);
    QVERIFY(first.position_m);
    QVERIFY(std::fabs(*first.position_m - 0.5) < 1e-12);  // a 0.3, 0.4 step is 0.5 m
    QVERIFY(std::fabs(*first.attitude_deg - 3.0) < 1e-9);   // 179 vs -178 is 3 deg apart, not 357
    QVERIFY(first.state_agrees);

    RecordedFrameResult lost{11, 1.1, "Tracking", poseAt(8.0, 0.0, 0.0, 0.0, 0.0, 0.0)};
    auto second = difference.add(11, "Lost", std::nullopt, lost);
    QVERIFY(!second.state_agrees);
    QVERIFY(!second.pose_presence_agrees);
    QVERIFY(!second.position_m);
    QCOMPARE(second.recorded_state, std::string("Tracking"));

    RecordedFrameResult close{12, 1.2, "Tracking", poseAt(7.0, 0.0, 0.0, 0.0, 0.0, 0.0)};
    (void)difference.add(12, "Tracking", poseAt(7.0, 0.0, 0.1, 0.0, 0.0, 10.0), close);

    const RunDifference& run = difference.run();
    QCOMPARE(run.frames_compared, std::uint64_t{3});
    QCOMPARE(run.frames_with_both_poses, std::uint64_t{2});
    QCOMPARE(run.state_disagreements, std::uint64_t{1});
    QCOMPARE(run.pose_presence_disagreements, std::uint64_t{1});
    QVERIFY(std::fabs(run.max_position_m - 0.5) < 1e-12);
    QCOMPARE(run.max_position_frame, std::uint64_t{10});
    QVERIFY(std::fabs(run.max_attitude_deg - 10.0) < 1e-9);
    QVERIFY(difference.last() && difference.last()->frame == 12);

    difference.reset();
    QCOMPARE(difference.run().frames_compared, std::uint64_t{0});
    QVERIFY(!difference.last());
  }
};

QTEST_GUILESS_MAIN(TestReplayDifference)
#include "tst_replay_difference.moc"
