// PosePlotPanel: estimate and truth over time, buffered into the charts.
#include <QtTest>

#include "docksight/ui/panels/pose_plot_panel.hpp"

using namespace docksight;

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
};

QTEST_MAIN(TestPosePlotPanel)
#include "tst_pose_plot_panel.moc"
