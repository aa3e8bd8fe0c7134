// How a simulated run sets its exposures without an oracle: an operator's schedule file, the
// trial operator's exposure per test setting, and the closed loop through an exposure feedback
// (settling frames, the next frame's exposure, a frame period at most).
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <map>
#include <vector>

#include "docksight/io/sequence.hpp"
#include "docksight/simulator/exposure_schedule.hpp"
#include "docksight/simulator/simulation_run.hpp"
#include "docksight/simulator/simulator.hpp"
#include "simulator_test_support.hpp"

using namespace docksight;
using namespace docksight::core;

namespace {

std::vector<double> writtenExposures_us(const std::string& directory) {
  std::vector<double> exposures;
  auto reader = SequenceReader::open(directory);
  if (!reader) return exposures;
  for (std::size_t i = 0; i < reader.value()->frameCount(); ++i) {
    auto frame = reader.value()->read(i);
    if (frame) exposures.push_back(frame.value()->exposure_us);
  }
  return exposures;
}

}  // namespace

class TestSimulatedExposure final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void scheduleIsRead() {
    auto schedule = ExposureSchedule::parse("# operator's log\nfrom_frame,exposure_us\n0,500\n10, 2000\n25,150.5\n",
                                            "log.csv", 1.0, 2e6);
    QVERIFY2(schedule.isOk(), schedule.error().c_str());
    QCOMPARE(schedule->steps().size(), std::size_t{3});
    QCOMPARE(schedule->exposureAt_us(0), 500.0);
    QCOMPARE(schedule->exposureAt_us(9), 500.0);
    QCOMPARE(schedule->exposureAt_us(10), 2000.0);
    QCOMPARE(schedule->exposureAt_us(1000), 150.5);
  }

  void badSchedulesAreRefused_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");
    QTest::newRow("empty") << "" << "empty";
    QTest::newRow("other header") << "frame,us\n0,5\n" << "line 1: the header";
    QTest::newRow("no steps") << "from_frame,exposure_us\n" << "no step";
    QTest::newRow("not from 0") << "from_frame,exposure_us\n3,100\n" << "line 2: the first step must be from frame 0";
    QTest::newRow("not increasing") << "from_frame,exposure_us\n0,100\n5,200\n5,300\n" << "line 4: from_frame must increase";
    QTest::newRow("negative frame") << "from_frame,exposure_us\n-1,100\n" << "line 2: from_frame must be a whole number";
    QTest::newRow("fractional frame") << "from_frame,exposure_us\n0.5,100\n" << "from_frame must be a whole number";
    QTest::newRow("exposure text") << "from_frame,exposure_us\n0,fast\n" << "exposure_us must be a number";
    QTest::newRow("exposure too long") << "from_frame,exposure_us\n0,3e6\n" << "exposure_us must be from 1 to";
    QTest::newRow("exposure nan") << "from_frame,exposure_us\n0,nan\n" << "exposure_us must be a number";
    QTest::newRow("three fields") << "from_frame,exposure_us\n0,100,2\n" << "expected two fields";
  }
  void badSchedulesAreRefused() {
    QFETCH(QString, text);
    QFETCH(QString, message);
    auto schedule = ExposureSchedule::parse(text.toStdString(), "log.csv", 1.0, 2e6);
    QVERIFY(!schedule.isOk());
    QVERIFY2(QString::fromStdString(schedule.error()).contains(message), schedule.error().c_str());
    QVERIFY(QString::fromStdString(schedule.error()).startsWith("log.csv"));
  }

  void runFollowsTheSchedule() {
    QTemporaryDir dir;
    SimulationRunOptions options;
    options.scenario = "static";
    options.out_directory = dir.filePath("scheduled").toStdString();
    options.scenario_options.frames = 6;
    options.exposure_schedule = ExposureSchedule::parse("from_frame,exposure_us\n0,300\n4,1200\n", "s", 1.0, 2e6).value();
    QVERIFY(runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv()).isOk());
    QCOMPARE(writtenExposures_us(options.out_directory), (std::vector<double>{300, 300, 300, 300, 1200, 1200}));
  }

  // The barge operator sets one exposure per test setting (range and depth), from a nominal
  // nose-on view: every pose of the setting shares it, whatever its yaw or image position,
  // where the oracle gives each pose its own.
  void operatorHoldsOneExposurePerSetting() {
    QTemporaryDir dir;
    SimulationRunOptions options;
    options.scenario = "barge";
    options.scenario_options.depth_m = 20.0;
    options.scenario_options.frames_per_pose = 1;
    options.scenario_options.horizontal_positions = 2;
    options.scenario_options.frames = 60;
    auto scenario = makeScenario("barge", options.scenario_options);
    QVERIFY(scenario.isOk());
    options.operator_exposure = true;
    options.out_directory = dir.filePath("operator").toStdString();
    QVERIFY(runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv()).isOk());
    const auto by_operator = writtenExposures_us(options.out_directory);
    options.operator_exposure = false;
    options.out_directory = dir.filePath("truth").toStdString();
    QVERIFY(runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv()).isOk());
    const auto by_truth = writtenExposures_us(options.out_directory);
    QCOMPARE(by_operator.size(), std::size_t{60});
    QCOMPARE(by_truth.size(), std::size_t{60});
    // Frames by their setting (the operator's nominal range).
    std::map<double, std::vector<std::size_t>> settings;
    for (std::size_t i = 0; i < 60; ++i) settings[scenario.value()->operatorReference(i)->pose.range_m()].push_back(i);
    QVERIFY(settings.size() >= 2);
    std::vector<double> setting_exposures;
    bool oracle_varies = false;
    for (const auto& [range_m, frames] : settings) {
      for (std::size_t i : frames) QCOMPARE(by_operator[i], by_operator[frames.front()]);
      setting_exposures.push_back(by_operator[frames.front()]);
      for (std::size_t i : frames) oracle_varies = oracle_varies || by_truth[i] > 1.2 * by_truth[frames.front()];
    }
    QVERIFY(setting_exposures[1] > 1.5 * setting_exposures[0]);  // 5 m needs far more light than 2 m
    QVERIFY(oracle_varies);
    // Frame 0 is the nominal view itself (nose-on, level, on the axis): there the two agree.
    QCOMPARE(by_operator[0], by_truth[0]);
  }

  void scenarioWithoutOperatorIsRefused() {
    QTemporaryDir dir;
    SimulationRunOptions options;
    options.scenario = "docking";
    options.scenario_options.frames = 2;
    options.operator_exposure = true;
    options.out_directory = dir.filePath("docking").toStdString();
    auto run = runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv());
    QVERIFY(!run.isOk());
    QVERIFY2(QString::fromStdString(run.error()).contains("no operator"), run.error().c_str());
    QVERIFY(scenarioHasOperator("barge"));
    QVERIFY(!scenarioHasOperator("docking"));
  }

  // Closed loop: the feedback sees every rendered frame, settling ones included, on a clock of
  // its own; its answer is the next frame's exposure, never longer than a frame period.
  void feedbackSetsTheNextFramesExposure() {
    QTemporaryDir dir;
    SimulationRunOptions options;
    options.scenario = "static";
    options.scenario_options.frames = 4;
    options.settle_frames = 3;
    options.initial_exposure_us = 400.0;
    std::vector<double> seen_us;
    std::vector<std::int64_t> seen_ns;
    options.exposure_feedback = [&](const Frame& frame) -> std::optional<double> {
      seen_us.push_back(frame.exposure_us);
      seen_ns.push_back(frame.timestamp_ns);
      if (seen_us.size() == 5) return 5.0e6;  // beyond the 100 ms frame period at 10 Hz
      return frame.exposure_us * 2.0;
    };
    options.out_directory = dir.filePath("loop").toStdString();
    auto run = runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv());
    QVERIFY2(run.isOk(), run.error().c_str());
    // 3 settling frames at the one held pose, then 4 written: 400, 800, 1600 settle; 3200
    // written first; then 100000 (capped) and doubling, capped again.
    QCOMPARE(seen_us, (std::vector<double>{400, 800, 1600, 3200, 6400, 100000, 100000}));
    QCOMPARE(writtenExposures_us(options.out_directory), (std::vector<double>{3200, 6400, 100000, 100000}));
    for (std::size_t i = 1; i < seen_ns.size(); ++i) QCOMPARE(seen_ns[i] - seen_ns[i - 1], std::int64_t{100'000'000});
  }

  void badClosedLoopOptionsAreRefused() {
    QTemporaryDir dir;
    SimulationRunOptions options;
    options.scenario = "static";
    options.scenario_options.frames = 2;
    options.out_directory = dir.filePath("bad").toStdString();
    options.exposure_feedback = [](const Frame&) -> std::optional<double> { return std::nullopt; };
    options.initial_exposure_us = -5.0;
    QVERIFY(!runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv()).isOk());
    options.initial_exposure_us = 100.0;
    options.settle_frames = -1;
    QVERIFY(!runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv()).isOk());
  }
};

QTEST_GUILESS_MAIN(TestSimulatedExposure)
#include "tst_simulated_exposure.moc"
