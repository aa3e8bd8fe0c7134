// PosePlotPanel: estimate, truth and (in a replay) the recorded estimate over time, buffered
// into the charts; pause, zoom, and export as PNG and CSV.
#include <QtTest>

#include <QImage>
#include <QTemporaryDir>

#include "docksight/io/csv.hpp"
#include "docksight/ui/panels/pose_plot_panel.hpp"
#include "docksight/units.hpp"

using namespace docksight;

namespace {

// Frame i at 0.1 s steps with an estimate, the truth on every frame and, on even frames, a
// recorded estimate 0.2 m further.
void feed(ui::PosePlotPanel& panel, int first, int count) {
  for (int i = first; i < first + count; ++i) {
    core::FrameResult result;
    result.timestamp_ns = i * 100'000'000LL;
    core::PoseSolution solution;
    solution.valid = true;
    solution.pose.position_m = {8.0 - 0.1 * i, 0.5, -0.2};
    solution.pose.yaw_rad = core::degToRad(10.0);
    result.measurement = solution;
    auto frame = std::make_shared<core::Frame>();
    core::GroundTruth truth;
    truth.pose.position_m = {8.0 - 0.1 * i, 0.45, -0.2};
    frame->truth = std::make_shared<core::GroundTruth>(truth);
    result.frame = frame;
    core::RecordedFrameResult recorded;
    recorded.frame = static_cast<std::uint64_t>(i);
    core::Pose pose = solution.pose;
    pose.position_m.x() += 0.2;
    recorded.pose = pose;
    panel.showResult(result, i % 2 == 0 ? &recorded : nullptr);
  }
}

}  // namespace

class TestPosePlotPanel : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void plotsPosesOnlyWhenThereIsOne() {
    ui::PosePlotPanel panel;
    for (int i = 0; i < 10; ++i) {
      core::FrameResult result;
      result.timestamp_ns = i * 100'000'000LL;
      if (i % 2 == 0) {
        core::PoseSolution solution;
        solution.valid = true;
        solution.pose.position_m = {8.0 - 0.1 * i, 0.0, 0.0};
        result.measurement = solution;
      }
      panel.showResult(result);
    }
    QCOMPARE(panel.pointCount(0), 0);  // buffered until flushed
    panel.flush();
    for (int plot = 0; plot < 6; ++plot) QCOMPARE(panel.pointCount(plot), 5);
    // A source that starts again starts new plots.
    core::FrameResult restart;
    restart.timestamp_ns = 0;
    panel.showResult(restart);
    panel.flush();
    QCOMPARE(panel.pointCount(0), 0);
  }

  // In a replay, the recording's own estimate is a third series in each plot.
  void recordedSeriesAppears() {
    ui::PosePlotPanel panel;
    feed(panel, 0, 10);
    panel.flush();
    for (int plot = 0; plot < 6; ++plot) {
      QCOMPARE(panel.pointCount(plot, ui::PosePlotPanel::Series::Estimate), 10);
      QCOMPARE(panel.pointCount(plot, ui::PosePlotPanel::Series::Truth), 10);
      QCOMPARE(panel.pointCount(plot, ui::PosePlotPanel::Series::Recorded), 5);
    }
  }

  // Paused, the view keeps what it showed while new points are collected; resume shows them.
  void pauseFreezesAndResumeCatchesUp() {
    ui::PosePlotPanel panel;
    feed(panel, 0, 10);
    panel.flush();
    panel.setPaused(true);
    QVERIFY(panel.isPaused());
    feed(panel, 10, 20);
    panel.flush();
    QCOMPARE(panel.pointCount(0), 10);
    panel.setPaused(false);
    QCOMPARE(panel.pointCount(0), 30);
    QCOMPARE(panel.pointCount(0, ui::PosePlotPanel::Series::Recorded), 15);
  }

  // A zoomed chart keeps the operator's view while points arrive; reset follows them again.
  void zoomHoldsAndResets() {
    ui::PosePlotPanel panel;
    panel.resize(900, 400);
    panel.show();
    feed(panel, 0, 20);
    panel.flush();
    QVERIFY(!panel.isZoomed());
    panel.zoom(2.0);
    QVERIFY(panel.isZoomed());
    feed(panel, 20, 20);
    panel.flush();
    QVERIFY(panel.isZoomed());
    QCOMPARE(panel.pointCount(0), 40);  // data still reaches the zoomed chart
    panel.resetZoom();
    QVERIFY(!panel.isZoomed());
  }

  // PNG: the six plots; CSV: time_s and every plot's three series, one row per plotted time,
  // nan where a series has no point.
  void exportsPngAndCsv() {
    QTemporaryDir dir;
    ui::PosePlotPanel panel;
    panel.resize(900, 400);
    panel.show();
    feed(panel, 0, 12);
    panel.flush();
    const QString png = dir.filePath("plots.png");
    QVERIFY(panel.exportPng(png));
    const QImage image(png);
    QVERIFY(!image.isNull());
    QVERIFY(image.width() > 300 && image.height() > 100);

    const QString csv = dir.filePath("plots.csv");
    QVERIFY(panel.exportCsv(csv));
    auto table = core::readCsv(csv.toStdString());
    QVERIFY2(table, table.isOk() ? "" : table.error().c_str());
    QCOMPARE(table->columns, ui::PosePlotPanel::csvColumns());
    QCOMPARE(table->columns.size(), std::size_t{1 + 6 * 3});
    QCOMPARE(table->columns.front(), std::string("time_s"));
    QCOMPARE(table->columns[1], std::string("xi_m_estimate"));
    QCOMPARE(table->columns[2], std::string("xi_m_truth"));
    QCOMPARE(table->columns[3], std::string("xi_m_recorded"));
    QCOMPARE(table->columns.back(), std::string("yaw_deg_recorded"));
    QCOMPARE(table->rows.size(), std::size_t{12});
    const int time = table->columnIndex("time_s");
    const int estimate = table->columnIndex("xi_m_estimate");
    const int recorded = table->columnIndex("xi_m_recorded");
    const int mu_truth = table->columnIndex("mu_m_truth");
    const int yaw = table->columnIndex("yaw_deg_estimate");
    QCOMPARE(core::parseCsvNumber(table->rows[3][static_cast<std::size_t>(time)]).value(), 0.3);
    QCOMPARE(core::parseCsvNumber(table->rows[3][static_cast<std::size_t>(estimate)]).value(), 7.7);
    QCOMPARE(table->rows[3][static_cast<std::size_t>(recorded)], std::string("nan"));  // odd frame: none
    QCOMPARE(core::parseCsvNumber(table->rows[4][static_cast<std::size_t>(recorded)]).value(), 7.8);
    QCOMPARE(core::parseCsvNumber(table->rows[4][static_cast<std::size_t>(mu_truth)]).value(), 0.45);
    QVERIFY(std::fabs(core::parseCsvNumber(table->rows[4][static_cast<std::size_t>(yaw)]).value() - 10.0) < 1e-6);
    QVERIFY(!panel.exportCsv(dir.filePath("missing/dir/plots.csv")));
  }
};

QTEST_MAIN(TestPosePlotPanel)
#include "tst_pose_plot_panel.moc"
