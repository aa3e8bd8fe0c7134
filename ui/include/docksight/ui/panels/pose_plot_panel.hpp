#pragma once
// Six small plots of the pose over the last minute of frame time: position xi, mu, nu (m) and
// roll, pitch, yaw (deg), the estimate against the truth when the source has it, and, in a
// replay of a recording with results, the recorded estimate as a third series. Points are
// buffered and handed to Qt Charts a few times a second: a chart redraw per frame would cost
// more than the whole pipeline.
//
// Pause freezes the view while points keep being buffered (resume catches up). A rubber band
// (left drag) or the wheel zooms a chart, right click zooms out, Reset zoom goes back to
// following the newest points. Export writes the six plots as one PNG, or the plotted points
// as CSV: time_s, then <plot>_<series> for each plot (xi_m, mu_m, nu_m, roll_deg, pitch_deg,
// yaw_deg) and series (estimate, truth, recorded), one row per plotted time, "nan" where a
// series has no point at that time.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <QPointF>
#include <QWidget>

#include "docksight/frame_result.hpp"
#include "docksight/io/recorded_results.hpp"
#include "docksight/status.hpp"

class QChart;
class QLabel;
class QLineSeries;
class QPushButton;
class QValueAxis;

namespace docksight::ui {

class PosePlotPanel final : public QWidget {
  Q_OBJECT

 public:
  enum class Series { Estimate = 0, Truth, Recorded };
  static constexpr int kPlots = 6;
  static constexpr int kSeries = 3;

  explicit PosePlotPanel(QWidget* parent = nullptr);

  // `recorded`: the recording's own result for this frame, in a replay.
  void showResult(const core::FrameResult& result, const core::RecordedFrameResult* recorded = nullptr);
  void clear();
  // Hands buffered points to the charts (done on a timer; tests call it). Nothing while paused.
  void flush();
  int pointCount(int plot) const;  // estimate points in plot 0..5
  int pointCount(int plot, Series series) const;

  void setPaused(bool paused);
  bool isPaused() const { return paused_; }
  void resetZoom();
  bool isZoomed() const;
  // Zooms every chart by `factor` (> 1 in) about its centre, as the wheel does on one.
  void zoom(double factor);

  core::Status exportPng(const QString& path);
  core::Status exportCsv(const QString& path) const;
  // The CSV's header, as exportCsv writes it.
  static std::vector<std::string> csvColumns();

 private:
  struct Plot {
    QChart* chart = nullptr;
    std::array<QLineSeries*, kSeries> series{};
    QValueAxis* time_axis = nullptr;
    QValueAxis* value_axis = nullptr;
    std::array<std::vector<QPointF>, kSeries> pending;
    std::array<std::optional<double>, kSeries> last;  // unwrapped, degrees (angles only)
  };
  void exportWithDialog(bool png);

  std::array<Plot, kPlots> plots_;
  QWidget* charts_ = nullptr;
  QPushButton* pause_ = nullptr;
  QLabel* export_status_ = nullptr;
  double window_s_ = 60.0;
  double last_time_s_ = -1.0e300;
  bool paused_ = false;
};

}  // namespace docksight::ui
