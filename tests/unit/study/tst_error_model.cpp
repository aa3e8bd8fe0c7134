// The error model: merged cells against statistics computed directly from the frames, the
// confidence intervals' behaviour, and the quantile functions against the tables.
#include <QJsonDocument>
#include <QTest>
#include <cmath>
#include <random>

#include "docksight/pose/pose_consistency.hpp"
#include "docksight/study/error_model.hpp"
#include "docksight/study/study_statistics.hpp"
#include "docksight/study/trial_error_cells.hpp"

using namespace docksight::core;

namespace {

PoseErrorSample sampleAt(double range_m, int n_leds, double range_pct, double bearing_deg) {
  PoseErrorSample s;
  s.true_range_m = range_m;
  s.n_leds = n_leds;
  s.error = {range_pct, bearing_deg, -bearing_deg, 0.5 * range_pct, 0.1, 2.0 * bearing_deg};
  return s;
}

StudyPlan planOf(const char* text) {
  auto plan = studyPlanFromJson(QJsonDocument::fromJson(QByteArray(text)).object(), "p.json", "/");
  return plan ? plan.value() : StudyPlan{};
}

}  // namespace

class TestErrorModel : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void quantilesMatchTables_data() {
    QTest::addColumn<QString>("which");
    QTest::addColumn<double>("p");
    QTest::addColumn<double>("dof");
    QTest::addColumn<double>("expected");
    QTest::addColumn<double>("tolerance");
    QTest::newRow("z 0.975") << "z" << 0.975 << 0.0 << 1.959964 << 1e-6;
    QTest::newRow("z 0.01") << "z" << 0.01 << 0.0 << -2.326348 << 1e-6;
    QTest::newRow("t 1") << "t" << 0.975 << 1.0 << 12.7062 << 1e-3;
    QTest::newRow("t 2") << "t" << 0.975 << 2.0 << 4.3027 << 1e-3;
    QTest::newRow("t 3") << "t" << 0.975 << 3.0 << 3.1824 << 6e-3;
    QTest::newRow("t 4") << "t" << 0.975 << 4.0 << 2.7764 << 3e-3;
    QTest::newRow("t 9") << "t" << 0.975 << 9.0 << 2.2622 << 1e-3;
    QTest::newRow("t 24") << "t" << 0.975 << 24.0 << 2.0639 << 1e-3;
    QTest::newRow("chi2 3 lower") << "chi2" << 0.025 << 3.0 << 0.2158 << 1e-3;
    QTest::newRow("chi2 10 upper") << "chi2" << 0.975 << 10.0 << 20.4832 << 1e-3;
  }

  void quantilesMatchTables() {
    QFETCH(QString, which);
    QFETCH(double, p);
    QFETCH(double, dof);
    QFETCH(double, expected);
    QFETCH(double, tolerance);
    const double got = which == "z" ? normalQuantile(p) : which == "t" ? studentTQuantile(p, dof) : chiSquareQuantile(p, dof);
    QVERIFY2(std::abs(got - expected) <= tolerance, qPrintable(QString("got %1, table %2").arg(got).arg(expected)));
  }

  void cellsRoundTripThroughJsonExactly() {
    TrialErrorCells cells(2.0);
    std::mt19937 random(3);
    std::normal_distribution<double> noise(0.1, 0.7);
    for (int i = 0; i < 200; ++i) cells.add(sampleAt(2.0 + 0.05 * i, 3 + i % 4, noise(random), noise(random)));
    const QJsonArray json = QJsonDocument::fromJson(QJsonDocument(cells.toJson()).toJson()).array();
    auto back = TrialErrorCells::fromJson(json, 2.0, "summary.json");
    QVERIFY2(back, back ? "" : back.error().c_str());
    QCOMPARE(back->cells().size(), cells.cells().size());
    for (const auto& [key, sums] : cells.cells()) {
      const ErrorSums& other = back->cells().at(key);
      QCOMPARE(other.count, sums.count);
      for (std::size_t q = 0; q < kStudyQuantities; ++q) {
        QCOMPARE(other.sum[q], sums.sum[q]);        // bit for bit
        QCOMPARE(other.sum_sq[q], sums.sum_sq[q]);
      }
    }
    // 6 LEDs count with 5 (5+), range_m follows from the percentage.
    QVERIFY(cells.cells().count(ErrorCellKey{1, 5}));
    QVERIFY(!cells.cells().count(ErrorCellKey{1, 6}));
    const StudyErrors e = studyErrorsOf(sampleAt(10.0, 5, 2.0, 0.3));
    QCOMPARE(e[1], 0.2);
    QCOMPARE(e[2], 0.3);
  }

  void mergedCellsEqualDirectStatistics() {
    const StudyPlan plan = planOf(
        R"({"name": "m", "design": "grid", "seeds": 3, "factors": {"start_range_m": [9], "depth_m": [3]}})");
    QCOMPARE(plan.trials.size(), std::size_t(3));
    std::vector<TrialRecord> records;
    std::vector<PoseErrorSample> all;
    std::mt19937 random(11);
    for (const StudyTrial& trial : plan.trials) {
      std::normal_distribution<double> noise(0.3 * trial.index, 1.0 + trial.index);
      TrialRecord record;
      record.trial = &trial;
      record.cells = TrialErrorCells(plan.range_bin_m);
      for (int i = 0; i < 60 + 17 * trial.index; ++i) {
        const PoseErrorSample s = sampleAt(2.0 + 0.11 * i, 3 + (i / 7) % 3, noise(random), noise(random));
        record.cells.add(s);
        all.push_back(s);
      }
      record.first_pose_range_m = 9.0 - trial.index;
      records.push_back(record);
    }
    const ErrorModel model = buildErrorModel(plan, records);
    QCOMPARE(model.conditions.size(), std::size_t(1));
    QCOMPARE(model.trials_merged, std::size_t(3));
    std::size_t frames = 0;
    for (const ErrorModelCell& cell : model.cells) {
      std::vector<StudyErrors> in_cell;
      for (const PoseErrorSample& s : all)
        if (s.true_range_m >= cell.range_bin_low_m && s.true_range_m < cell.range_bin_high_m &&
            ledCountClass(s.n_leds) == cell.led_count)
          in_cell.push_back(studyErrorsOf(s));
      QCOMPARE(cell.pooled.count, in_cell.size());
      frames += in_cell.size();
      for (std::size_t q = 0; q < kStudyQuantities; ++q) {
        double mean = 0.0;
        for (const StudyErrors& e : in_cell) mean += e[q];
        mean /= static_cast<double>(in_cell.size());
        double ss = 0.0;
        for (const StudyErrors& e : in_cell) ss += (e[q] - mean) * (e[q] - mean);
        const double std_dev = in_cell.size() > 1 ? std::sqrt(ss / static_cast<double>(in_cell.size() - 1)) : 0.0;
        QVERIFY(std::abs(cell.quantities[q].bias - mean) <= 1e-12 * std::max(1.0, std::abs(mean)));
        // From sums of squares: exact to rounding, which for a constant error (pitch here) leaves
        // the square root of a rounding residue.
        QVERIFY(std::abs(cell.quantities[q].std_dev - std_dev) <= 1e-7 + 1e-10 * std_dev);
      }
    }
    QCOMPARE(frames, all.size());
    QCOMPARE(model.conditions[0].first_pose_range_m.trials, std::size_t(3));
    QCOMPARE(model.conditions[0].first_pose_range_m.mean, 8.0);
    QCOMPARE(model.conditions[0].first_pose_range_m.min, 7.0);
    // The CSV has a row per cell and the condition's columns.
    const QString csv = QString::fromStdString(model.toCsv());
    QCOMPARE(csv.count('\n'), static_cast<qsizetype>(model.cells.size() + 1));
    QVERIFY(csv.startsWith("scenario,") == false && csv.startsWith("depth_m,range_bin_low_m,"));
  }

  // Frames that share a trial-level offset count as one; independent ones count each.
  void effectiveCountFollowsTheCorrelation() {
    std::mt19937 random(5);
    std::normal_distribution<double> unit(0.0, 1.0);
    std::vector<ErrorSums> independent(8), offset(8);
    for (int t = 0; t < 8; ++t) {
      const double trial_offset = 5.0 * unit(random);
      for (int i = 0; i < 100; ++i) {
        StudyErrors a{}, b{};
        a.fill(unit(random));
        b.fill(trial_offset + 0.01 * unit(random));
        independent[t].add(a);
        offset[t].add(b);
      }
    }
    const auto free_estimate = estimateCell(independent)[0];
    const auto tied_estimate = estimateCell(offset)[0];
    QVERIFY2(free_estimate.effective_count > 400.0, qPrintable(QString::number(free_estimate.effective_count)));
    QVERIFY2(tied_estimate.effective_count < 9.0, qPrintable(QString::number(tied_estimate.effective_count)));
    QVERIFY(free_estimate.std_ci && tied_estimate.std_ci);
    QVERIFY(free_estimate.std_ci->first < free_estimate.std_dev && free_estimate.std_dev < free_estimate.std_ci->second);
    // Fewer effective frames: a wider interval, relative to the estimate.
    const double free_width = (free_estimate.std_ci->second - free_estimate.std_ci->first) / free_estimate.std_dev;
    const double tied_width = (tied_estimate.std_ci->second - tied_estimate.std_ci->first) / tied_estimate.std_dev;
    QVERIFY(tied_width > 3.0 * free_width);
    // The bias interval comes from the trials' means: wide when they scatter.
    QVERIFY(tied_estimate.bias_ci->second - tied_estimate.bias_ci->first > 1.0);
    QVERIFY(free_estimate.bias_ci->second - free_estimate.bias_ci->first < 0.5);
    // One trial: no interval.
    const auto single = estimateCell({independent[0]})[0];
    QVERIFY(!single.bias_ci && !single.std_ci);
  }
};

QTEST_GUILESS_MAIN(TestErrorModel)
#include "tst_error_model.moc"
