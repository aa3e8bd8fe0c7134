// runSimulation (docksight-cli simulate): a complete sequence directory whose truth rows match
// its frames.
#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/core.hpp>

#include "docksight/io/sequence.hpp"
#include "docksight/simulator/simulation_run.hpp"
#include "simulator_test_support.hpp"

using namespace docksight;
using namespace docksight::core;

class TestSimulationRun final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void bargeRunWritesMatchingTruth() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string out = dir.filePath("barge-run").toStdString();
    SimulationRunOptions options;
    options.scenario = "barge";
    options.out_directory = out;
    options.scenario_options.frames = 24;
    options.scenario_options.seed = 3;
    auto summary = runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv());
    QVERIFY2(summary.isOk(), summary.error().c_str());
    QCOMPARE(summary->frames_written, std::size_t{24});

    auto reader = SequenceReader::open(out);
    QVERIFY2(reader.isOk(), reader.error().c_str());
    QCOMPARE(reader.value()->frameCount(), std::size_t{24});
    QVERIFY(reader.value()->hasTruth());
    auto scenario = makeScenario("barge", options.scenario_options);
    QVERIFY(scenario.isOk());
    for (std::size_t i = 0; i < 24; ++i) {
      auto frame = reader.value()->read(i);
      QVERIFY2(frame.isOk(), frame.error().c_str());
      QVERIFY(frame.value()->truth);
      const ScenarioSample sample = *scenario.value()->sample(i);
      QVERIFY((frame.value()->truth->pose.position_m - sample.pose.position_m).norm() < 1e-5);
      QCOMPARE(frame.value()->truth->leds.size(), std::size_t{5});
      QCOMPARE(frame.value()->image.cols, 696);
      QVERIFY(frame.value()->exposure_us >= 1.0);
    }
    // Never overwrites a recording.
    QVERIFY(!runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv()).isOk());
  }

  void fixedExposureIsStamped() {
    QTemporaryDir dir;
    SimulationRunOptions options;
    options.scenario = "static";
    options.out_directory = dir.filePath("static").toStdString();
    options.scenario_options.frames = 3;
    options.exposure_us = 1234.0;
    auto summary = runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv());
    QVERIFY2(summary.isOk(), summary.error().c_str());
    auto reader = SequenceReader::open(options.out_directory);
    QVERIFY(reader.isOk());
    for (const auto& info : reader.value()->frames()) QCOMPARE(info.exposure_us, 1234.0);
  }

  // A covered lens: the frames of [0.2 s, 0.4 s) hold no light (no pixel near an LED's level,
  // no LED visible in their truth) at the exposure the others have; the frames around them
  // show the UUV as ever.
  void aCoveredLensSeesNothing() {
    QTemporaryDir dir;
    SimulationRunOptions options;
    options.scenario = "static";
    options.out_directory = dir.filePath("covered").toStdString();
    options.scenario_options.frames = 6;
    options.exposure_us = 3000.0;
    options.lens_covered = {{0.2, 0.4}};
    auto summary = runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv());
    QVERIFY2(summary.isOk(), summary.error().c_str());
    auto reader = SequenceReader::open(options.out_directory);
    QVERIFY(reader.isOk());
    for (std::size_t i = 0; i < 6; ++i) {
      auto frame = reader.value()->read(i);
      QVERIFY2(frame.isOk(), frame.error().c_str());
      const bool covered = i == 2 || i == 3;
      double brightest = 0.0;
      cv::minMaxLoc(frame.value()->image, nullptr, &brightest);
      int visible = 0;
      for (const auto& led : frame.value()->truth->leds) visible += led.visible ? 1 : 0;
      QCOMPARE(visible, covered ? 0 : 5);
      if (covered) QVERIFY2(brightest < 40.0, qPrintable(QString::number(brightest)));
      else QVERIFY2(brightest > 200.0, qPrintable(QString::number(brightest)));
    }
  }

  void coverIntervalsAreParsedAndChecked_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<double>("from_s");
    QTest::addColumn<double>("to_s");
    QTest::addColumn<QString>("problem");
    QTest::newRow("whole seconds") << "2-3" << 2.0 << 3.0 << "";
    QTest::newRow("fractions") << "0.25-1.5" << 0.25 << 1.5 << "";
    QTest::newRow("backwards") << "3-2" << 0.0 << 0.0 << "must end after it starts";
    QTest::newRow("empty") << "2-2" << 0.0 << 0.0 << "must end after it starts";
    QTest::newRow("negative") << "-1-2" << 0.0 << 0.0 << "before 0 s";
    QTest::newRow("no dash") << "2" << 0.0 << 0.0 << "FROM-TO";
    QTest::newRow("words") << "two-three" << 0.0 << 0.0 << "FROM-TO";
    QTest::newRow("trailing text") << "2-3s" << 0.0 << 0.0 << "FROM-TO";
    QTest::newRow("too long") << "0-2e6" << 0.0 << 0.0 << "1e6 s";
  }

  void coverIntervalsAreParsedAndChecked() {
    QFETCH(QString, text);
    QFETCH(double, from_s);
    QFETCH(double, to_s);
    QFETCH(QString, problem);
    const auto parsed = parseCoverInterval(text.toStdString());
    if (!problem.isEmpty()) {
      QVERIFY(!parsed);
      QVERIFY2(QString::fromStdString(parsed.error()).contains(problem), parsed.error().c_str());
      return;
    }
    QVERIFY2(parsed, parsed.isOk() ? "" : parsed.error().c_str());
    QCOMPARE(parsed->from_s, from_s);
    QCOMPARE(parsed->to_s, to_s);
    QVERIFY(coveredAt({parsed.value()}, from_s));
    QVERIFY(!coveredAt({parsed.value()}, to_s));
    QVERIFY(!coveredAt({parsed.value()}, from_s - 1e-9));
  }

  // Motion blur follows the scenario: the moving docking UUV's frames change, the still static
  // one's do not; the truth is the same either way. Out-of-range effects are refused by name.
  void imageEffectsReachTheFrames() {
    const auto run = [](const std::string& scenario, const ImageEffects& effects, const QString& directory) {
      SimulationRunOptions options;
      options.scenario = scenario;
      options.out_directory = directory.toStdString();
      options.scenario_options.frames = 3;
      options.exposure_us = 30000.0;
      options.image_effects = effects;
      auto summary = runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv());
      if (!summary) qFatal("runSimulation: %s", summary.error().c_str());
      auto reader = SequenceReader::open(options.out_directory);
      if (!reader) qFatal("%s", reader.error().c_str());
      std::vector<FramePtr> frames;
      for (std::size_t i = 0; i < 3; ++i) frames.push_back(reader.value()->read(i).value());
      return frames;
    };
    QTemporaryDir dir;
    ImageEffects blur;
    blur.motion_blur = true;
    const auto docking_sharp = run("docking", {}, dir.filePath("docking-sharp"));
    const auto docking_blurred = run("docking", blur, dir.filePath("docking-blurred"));
    const auto static_sharp = run("static", {}, dir.filePath("static-sharp"));
    const auto static_blurred = run("static", blur, dir.filePath("static-blurred"));
    for (std::size_t i = 0; i < 3; ++i) {
      QVERIFY(cv::norm(docking_sharp[i]->image, docking_blurred[i]->image, cv::NORM_INF) > 0.0);
      QCOMPARE(cv::norm(static_sharp[i]->image, static_blurred[i]->image, cv::NORM_INF), 0.0);
      QVERIFY((docking_sharp[i]->truth->pose.position_m - docking_blurred[i]->truth->pose.position_m).norm() < 1e-9);
    }

    SimulationRunOptions options;
    options.scenario = "static";
    options.out_directory = dir.filePath("refused").toStdString();
    options.image_effects.hot_pixel_fraction = 0.2;
    auto refused = runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv());
    QVERIFY(!refused.isOk());
    QVERIFY2(refused.error().find("hot_pixel_fraction") != std::string::npos, refused.error().c_str());
  }

  void badOptionsFail() {
    SimulationRunOptions options;
    options.scenario = "nowhere";
    options.out_directory = "/tmp/never-written";
    QVERIFY(!runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv()).isOk());
    options.scenario = "static";
    options.exposure_us = -5.0;
    QVERIFY(!runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv()).isOk());
    options.exposure_us.reset();
    options.out_directory.clear();
    QVERIFY(!runSimulation(options, simtest::shippedCamera(), simtest::shippedUuv()).isOk());
  }
};

QTEST_GUILESS_MAIN(TestSimulationRun)
#include "tst_simulation_run.moc"
