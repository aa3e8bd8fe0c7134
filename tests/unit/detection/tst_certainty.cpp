// The report's certainty rules (ALGORITHMS section 4), pinned with its numbers.
#include <QtTest>

#include "docksight/detection/certainty.hpp"

using docksight::core::gradientCertainty;
using docksight::core::thresholdCertainty;
using docksight::core::ThresholdCertaintyRules;

namespace {

// The report's rules, which the threshold detector's metadata declares as its defaults.
constexpr ThresholdCertaintyRules kReportRules{.bright_fraction = 0.9, .bright_min_area_px = 10.0,
                                               .medium_fraction = 0.7, .medium_min_area_px = 20.0,
                                               .full_area_px = 20.0};

}  // namespace

class TestCertainty final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void thresholdRules_data() {
    QTest::addColumn<double>("mean");
    QTest::addColumn<double>("area");
    QTest::addColumn<double>("full_scale");
    QTest::addColumn<double>("expected");
    // Rule 1: mean >= 90 % of 255 (229.5, i.e. 230 in 8-bit levels) and area >= 10 px.
    QTest::newRow("rule1 230 at 10 px") << 230.0 << 10.0 << 255.0 << 1.0;
    QTest::newRow("rule1 255 at 12 px") << 255.0 << 12.0 << 255.0 << 1.0;
    QTest::newRow("rule1 area 9 px falls to rule 4") << 230.0 << 9.0 << 255.0 << (9.0 / 20.0) * (230.0 / 255.0);
    QTest::newRow("229 at 10 px is not bright") << 229.0 << 10.0 << 255.0 << (10.0 / 20.0) * (229.0 / 255.0);
    // Rule 2: mean >= 70 % (178.5) and area >= 20 px.
    QTest::newRow("rule2 179 at 20 px") << 179.0 << 20.0 << 255.0 << 1.0;
    QTest::newRow("rule2 200 at 50 px") << 200.0 << 50.0 << 255.0 << 1.0;
    QTest::newRow("rule2 needs 20 px") << 200.0 << 19.0 << 255.0 << (19.0 / 20.0) * (200.0 / 255.0);
    // Rule 3: area > 20 px, dimmer: intensity / max.
    QTest::newRow("rule3 178 at 21 px") << 178.0 << 21.0 << 255.0 << 178.0 / 255.0;
    QTest::newRow("rule3 100 at 400 px") << 100.0 << 400.0 << 255.0 << 100.0 / 255.0;
    // Rule 4: area < 20 px, dimmer: (area / 20) * (intensity / max).
    QTest::newRow("rule4 100 at 5 px") << 100.0 << 5.0 << 255.0 << 0.25 * 100.0 / 255.0;
    QTest::newRow("rule4 51 at 1 px") << 51.0 << 1.0 << 255.0 << 0.05 * 0.2;
    // Rules 3 and 4 meet at 20 px.
    QTest::newRow("boundary 20 px") << 100.0 << 20.0 << 255.0 << 100.0 / 255.0;
    // The same fractions of a 12-bit full scale.
    QTest::newRow("12-bit rule1") << 0.9 * 4095.0 << 10.0 << 4095.0 << 1.0;
    QTest::newRow("12-bit rule4") << 1000.0 << 10.0 << 4095.0 << 0.5 * 1000.0 / 4095.0;
    // Nonsense in, zero out.
    QTest::newRow("zero area") << 255.0 << 0.0 << 255.0 << 0.0;
    QTest::newRow("zero full scale") << 255.0 << 30.0 << 0.0 << 0.0;
    QTest::newRow("nan mean") << std::nan("") << 30.0 << 255.0 << 0.0;
  }
  void thresholdRules() {
    QFETCH(double, mean);
    QFETCH(double, area);
    QFETCH(double, full_scale);
    QFETCH(double, expected);
    QCOMPARE(thresholdCertainty(mean, area, full_scale, kReportRules), expected);
  }

  void thresholdRulesAreParameters() {
    ThresholdCertaintyRules rules = kReportRules;
    rules.bright_fraction = 0.5;
    rules.bright_min_area_px = 2.0;
    QCOMPARE(thresholdCertainty(128.0, 2.0, 255.0, rules), 1.0);
    rules.full_area_px = 40.0;
    QCOMPARE(thresholdCertainty(100.0, 30.0, 255.0, rules), (30.0 / 40.0) * (100.0 / 255.0));
  }

  void gradientRule_data() {
    QTest::addColumn<double>("gradient");
    QTest::addColumn<double>("weight");
    QTest::addColumn<double>("expected");
    QTest::newRow("full gradient, full weight") << 255.0 << 1.0 << 1.0;
    QTest::newRow("half gradient") << 127.5 << 1.0 << 0.5;
    QTest::newRow("half weight late in docking") << 255.0 << 0.5 << 0.5;
    QTest::newRow("both") << 51.0 << 0.25 << 0.05;
    QTest::newRow("zero weight") << 200.0 << 0.0 << 0.0;
    QTest::newRow("clamped above") << 300.0 << 1.0 << 1.0;
    QTest::newRow("clamped below") << -5.0 << 1.0 << 0.0;
  }
  void gradientRule() {
    QFETCH(double, gradient);
    QFETCH(double, weight);
    QFETCH(double, expected);
    QCOMPARE(gradientCertainty(gradient, 255.0, weight), expected);
  }

  void gradientRuleRejectsBadMaximum() {
    QCOMPARE(gradientCertainty(100.0, 0.0, 1.0), 0.0);
    QCOMPARE(gradientCertainty(std::nan(""), 255.0, 1.0), 0.0);
  }
};

QTEST_GUILESS_MAIN(TestCertainty)
#include "tst_certainty.moc"
