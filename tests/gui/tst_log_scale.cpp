// LogScale: the exposure slider's logarithmic mapping.
#include <QtTest>

#include <cmath>

#include "docksight/ui/panels/log_scale.hpp"

using docksight::ui::LogScale;

class TestLogScale : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void mapping_data() {
    QTest::addColumn<double>("value");
    QTest::addColumn<int>("step");
    // 10 us .. 1 s over 1000 steps: 200 steps per decade.
    QTest::newRow("minimum") << 10.0 << 0;
    QTest::newRow("one decade") << 100.0 << 200;
    QTest::newRow("middle") << 10000.0 << 600;
    QTest::newRow("maximum") << 1.0e6 << 1000;
    QTest::newRow("below clamps") << 1.0 << 0;
    QTest::newRow("above clamps") << 1.0e9 << 1000;
  }
  void mapping() {
    QFETCH(double, value);
    QFETCH(int, step);
    const LogScale scale(10.0, 1.0e6, 1000);
    QCOMPARE(scale.toStep(value), step);
    const double back = scale.fromStep(step);
    const double expected = std::clamp(value, 10.0, 1.0e6);
    QVERIFY2(std::abs(back - expected) / expected < 1e-9, qPrintable(QString::number(back)));
  }

  void roundTripWithinAStep() {
    const LogScale scale(1.0, 2.0e6, 1000);
    for (double value = 1.5; value < 2.0e6; value *= 3.7) {
      const double back = scale.fromStep(scale.toStep(value));
      // One step is a ratio of (2e6)^(1/1000) ~ 1.0146; rounding keeps within half a step.
      QVERIFY(std::abs(std::log(back / value)) <= std::log(2.0e6) / 1000.0 / 2.0 + 1e-12);
    }
  }

  void invalidRangeFallsBack() {
    const LogScale scale(-5.0, 0.0, 0);
    QVERIFY(scale.minValue() > 0.0);
    QVERIFY(scale.maxValue() > scale.minValue());
    QVERIFY(scale.steps() >= 1);
    QCOMPARE(scale.toStep(qQNaN()), 0);
  }
};

QTEST_MAIN(TestLogScale)
#include "tst_log_scale.moc"
