// The aravis source's exposure labels: a change applies only to frames that arrive a guard
// (longest recent frame interval plus the old exposure) after it was written; frames already
// exposed keep the old value, and successive changes apply in order.
#include <QtTest>

#include "exposure_timeline.hpp"

using docksight::plugins::aravis::ExposureTimeline;

namespace {
constexpr std::int64_t kMs = 1'000'000;
}

class TestExposureTimeline final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void framesBeforeTheGuardKeepTheOldExposure_data();
  void framesBeforeTheGuardKeepTheOldExposure();
  void successiveChangesApplyInOrder();
  void aStreamRestartForgetsPendingChanges();
  void withoutFramesTheNominalIntervalIsTheGuard();
};

void TestExposureTimeline::framesBeforeTheGuardKeepTheOldExposure_data() {
  QTest::addColumn<double>("old_us");
  QTest::addColumn<qint64>("arrival_after_write_ms");
  QTest::addColumn<double>("expected_us");
  // Frames every 40 ms; the change from old_us to 500 us is written at 1000 ms.
  QTest::newRow("queued before the write") << 100.0 << qint64(-5) << 100.0;
  QTest::newRow("on the wire at the write") << 100.0 << qint64(10) << 100.0;
  QTest::newRow("just inside the guard") << 100.0 << qint64(40) << 100.0;
  QTest::newRow("after the guard") << 100.0 << qint64(41) << 500.0;
  // A long exposure in force before the change widens the guard by its length.
  QTest::newRow("long old exposure, inside") << 30000.0 << qint64(65) << 30000.0;
  QTest::newRow("long old exposure, after") << 30000.0 << qint64(71) << 500.0;
}

void TestExposureTimeline::framesBeforeTheGuardKeepTheOldExposure() {
  QFETCH(double, old_us);
  QFETCH(qint64, arrival_after_write_ms);
  QFETCH(double, expected_us);
  ExposureTimeline timeline;
  timeline.reset(old_us, 0);
  for (std::int64_t t = 0; t <= 960; t += 40) QCOMPARE(timeline.exposureForFrame(t * kMs), old_us);
  timeline.noteChange(1000 * kMs, 500.0);
  QCOMPARE(timeline.latestUs(), 500.0);
  QCOMPARE(timeline.exposureForFrame((1000 + arrival_after_write_ms) * kMs), expected_us);
  // Well after the guard every frame has the new exposure.
  QCOMPARE(timeline.exposureForFrame(1200 * kMs), 500.0);
}

void TestExposureTimeline::successiveChangesApplyInOrder() {
  ExposureTimeline timeline;
  timeline.reset(1000.0, 0);
  for (std::int64_t t = 0; t <= 400; t += 20) timeline.exposureForFrame(t * kMs);
  // Two writes 5 ms apart (guard 20 ms + the old exposure each).
  timeline.noteChange(400 * kMs, 500.0);
  timeline.noteChange(405 * kMs, 250.0);
  QCOMPARE(timeline.exposureForFrame(410 * kMs), 1000.0);
  QCOMPARE(timeline.exposureForFrame(422 * kMs), 500.0);   // 400 + 20 + 1 ms
  QCOMPARE(timeline.exposureForFrame(426 * kMs), 250.0);   // 405 + 20 + 0.5 ms
  // Writing the value already in force changes nothing.
  timeline.noteChange(430 * kMs, 250.0);
  QCOMPARE(timeline.exposureForFrame(431 * kMs), 250.0);
}

void TestExposureTimeline::aStreamRestartForgetsPendingChanges() {
  ExposureTimeline timeline;
  timeline.reset(100.0, 0);
  timeline.exposureForFrame(0);
  timeline.exposureForFrame(40 * kMs);
  timeline.noteChange(50 * kMs, 800.0);
  // The camera was reopened with 800 us applied before its stream started.
  timeline.reset(800.0, 0);
  QCOMPARE(timeline.exposureForFrame(51 * kMs), 800.0);
}

void TestExposureTimeline::withoutFramesTheNominalIntervalIsTheGuard() {
  ExposureTimeline timeline;
  timeline.reset(100.0, 10 * kMs);  // a 100 Hz camera
  timeline.noteChange(0, 200.0);
  QCOMPARE(timeline.exposureForFrame(9 * kMs), 100.0);
  QCOMPARE(timeline.exposureForFrame(11 * kMs), 200.0);
}

QTEST_GUILESS_MAIN(TestExposureTimeline)
#include "tst_exposure_timeline.moc"
