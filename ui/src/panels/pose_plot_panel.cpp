#include "docksight/ui/panels/pose_plot_panel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QChart>
#include <QChartView>
#include <QGridLayout>
#include <QLineSeries>
#include <QTimer>
#include <QValueAxis>

#include "docksight/units.hpp"

namespace docksight::ui {

namespace {

std::array<double, 6> poseValues(const core::Pose& pose) {
  return {pose.position_m.x(), pose.position_m.y(), pose.position_m.z(), core::radToDeg(pose.roll_rad),
          core::radToDeg(pose.pitch_rad), core::radToDeg(pose.yaw_rad)};
}

void trim(QLineSeries* series, double start_s) {
  int old = 0;
  const int count = series->count();
  while (old < count && series->at(old).x() < start_s) ++old;
  if (old > 0) series->removePoints(0, old);
}

}  // namespace

PosePlotPanel::PosePlotPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("posePlotPanel"));
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setSpacing(0);
  const char* titles[6] = {"xi (m)", "mu (m)", "nu (m)", "roll (deg)", "pitch (deg)", "yaw (deg)"};
  for (int i = 0; i < 6; ++i) {
    Plot& plot = plots_[static_cast<std::size_t>(i)];
    plot.chart = new QChart();
    plot.chart->setTitle(QString::fromLatin1(titles[i]));
    plot.chart->legend()->hide();
    plot.chart->setMargins(QMargins(2, 2, 2, 2));
    plot.chart->setBackgroundRoundness(0);
    plot.estimate = new QLineSeries(plot.chart);
    plot.estimate->setColor(QColor(255, 140, 13));
    plot.truth = new QLineSeries(plot.chart);
    QPen truth_pen(QColor(40, 160, 210));
    truth_pen.setStyle(Qt::DashLine);
    plot.truth->setPen(truth_pen);
    plot.chart->addSeries(plot.truth);
    plot.chart->addSeries(plot.estimate);
    plot.time_axis = new QValueAxis(plot.chart);
    plot.time_axis->setLabelFormat(QStringLiteral("%.0f"));
    plot.time_axis->setTickCount(4);
    plot.value_axis = new QValueAxis(plot.chart);
    plot.value_axis->setLabelFormat(QStringLiteral("%.1f"));
    plot.value_axis->setTickCount(3);
    plot.chart->addAxis(plot.time_axis, Qt::AlignBottom);
    plot.chart->addAxis(plot.value_axis, Qt::AlignLeft);
    for (QLineSeries* series : {plot.estimate, plot.truth}) {
      series->attachAxis(plot.time_axis);
      series->attachAxis(plot.value_axis);
    }
    auto* view = new QChartView(plot.chart, this);
    view->setRenderHint(QPainter::Antialiasing, false);
    view->setMinimumSize(120, 90);
    grid->addWidget(view, i / 3, i % 3);
  }
  auto* timer = new QTimer(this);
  connect(timer, &QTimer::timeout, this, &PosePlotPanel::flush);
  timer->start(250);
}

void PosePlotPanel::showResult(const core::FrameResult& result) {
  const double t_s = result.timestamp_ns * 1e-9;
  if (t_s < last_time_s_) clear();  // the source restarted
  last_time_s_ = t_s;
  // Angles are unwrapped against the previous point so that yaw near 180 deg does not draw
  // a vertical line at every wrap.
  const auto unwrap = [](double value_deg, const std::optional<double>& previous_deg) {
    if (!previous_deg) return value_deg;
    return value_deg + 360.0 * std::round((*previous_deg - value_deg) / 360.0);
  };
  const auto add = [&](const core::Pose& pose, bool truth) {
    const auto values = poseValues(pose);
    for (std::size_t i = 0; i < 6; ++i) {
      Plot& plot = plots_[i];
      auto& previous = truth ? plot.last_truth : plot.last_estimate;
      // An estimate's first angle follows the truth's branch, so both curves share one axis.
      const std::optional<double> reference = (previous || truth) ? previous : plot.last_truth;
      const double value = i >= 3 ? unwrap(values[i], reference) : values[i];
      previous = value;
      (truth ? plot.pending_truth : plot.pending_estimate).emplace_back(t_s, value);
    }
  };
  if (const auto pose = result.bestPose(); pose && pose->isFinite()) add(*pose, false);
  if (result.frame && result.frame->truth) add(result.frame->truth->pose, true);
}

void PosePlotPanel::clear() {
  for (auto& plot : plots_) {
    plot.estimate->clear();
    plot.truth->clear();
    plot.pending_estimate.clear();
    plot.pending_truth.clear();
    plot.last_estimate.reset();
    plot.last_truth.reset();
  }
  last_time_s_ = -1.0e300;
}

void PosePlotPanel::flush() {
  if (last_time_s_ < -1.0e299) return;
  const double start_s = last_time_s_ - window_s_;
  for (auto& plot : plots_) {
    if (plot.pending_estimate.empty() && plot.pending_truth.empty()) continue;
    plot.estimate->append(QList<QPointF>(plot.pending_estimate.begin(), plot.pending_estimate.end()));
    plot.truth->append(QList<QPointF>(plot.pending_truth.begin(), plot.pending_truth.end()));
    plot.pending_estimate.clear();
    plot.pending_truth.clear();
    trim(plot.estimate, start_s);
    trim(plot.truth, start_s);
    double low = std::numeric_limits<double>::infinity();
    double high = -std::numeric_limits<double>::infinity();
    for (QLineSeries* series : {plot.estimate, plot.truth})
      for (const QPointF& point : series->points()) {
        low = std::min(low, point.y());
        high = std::max(high, point.y());
      }
    if (std::isfinite(low) && std::isfinite(high)) {
      const double margin = std::max((high - low) * 0.1, 0.05);
      plot.value_axis->setRange(low - margin, high + margin);
    }
    plot.time_axis->setRange(std::max(start_s, 0.0), std::max(last_time_s_, start_s + 1.0));
  }
}

int PosePlotPanel::pointCount(int plot) const {
  if (plot < 0 || plot >= 6) return 0;
  return plots_[static_cast<std::size_t>(plot)].estimate->count();
}

}  // namespace docksight::ui
