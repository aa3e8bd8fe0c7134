#pragma once
// Six small plots of the pose over the last minute of frame time: position xi, mu, nu (m) and
// roll, pitch, yaw (deg), the estimate against the truth when the source has it. Points are
// buffered and handed to Qt Charts a few times a second: a chart redraw per frame would cost
// more than the whole pipeline.
#include <array>
#include <optional>
#include <vector>

#include <QPointF>
#include <QWidget>

#include "docksight/frame_result.hpp"

class QChart;
class QLineSeries;
class QValueAxis;

namespace docksight::ui {

class PosePlotPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit PosePlotPanel(QWidget* parent = nullptr);

  void showResult(const core::FrameResult& result);
  void clear();
  // Hands buffered points to the charts (done on a timer; tests call it directly).
  void flush();
  int pointCount(int plot) const;  // estimate points in plot 0..5

 private:
  struct Plot {
    QChart* chart = nullptr;
    QLineSeries* estimate = nullptr;
    QLineSeries* truth = nullptr;
    QValueAxis* time_axis = nullptr;
    QValueAxis* value_axis = nullptr;
    std::vector<QPointF> pending_estimate;
    std::vector<QPointF> pending_truth;
    std::optional<double> last_estimate;  // unwrapped, degrees (angles only)
    std::optional<double> last_truth;
  };
  std::array<Plot, 6> plots_;
  double window_s_ = 60.0;
  double last_time_s_ = -1.0e300;
};

}  // namespace docksight::ui
