#include "docksight/ui/panels/pose_plot_panel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <QChart>
#include <QChartView>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QTimer>
#include <QValueAxis>
#include <QVBoxLayout>
#include <QWheelEvent>

#include "docksight/io/csv.hpp"
#include "docksight/units.hpp"

namespace docksight::ui {

namespace {

constexpr std::array<const char*, PosePlotPanel::kPlots> kTitles{"xi (m)",     "mu (m)",      "nu (m)",
                                                                  "roll (deg)", "pitch (deg)", "yaw (deg)"};
constexpr std::array<const char*, PosePlotPanel::kPlots> kColumnNames{"xi_m",     "mu_m",      "nu_m",
                                                                       "roll_deg", "pitch_deg", "yaw_deg"};
constexpr std::array<const char*, PosePlotPanel::kSeries> kSeriesNames{"estimate", "truth", "recorded"};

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

// A chart view whose wheel zooms the chart about its centre.
class ZoomableChartView final : public QChartView {
 public:
  ZoomableChartView(QChart* chart, QWidget* parent) : QChartView(chart, parent) {
    setRubberBand(QChartView::RectangleRubberBand);
  }

 protected:
  void wheelEvent(QWheelEvent* event) override {
    const int delta = event->angleDelta().y();
    if (delta == 0) return;
    chart()->zoom(delta > 0 ? 1.25 : 0.8);
    event->accept();
  }
};

}  // namespace

PosePlotPanel::PosePlotPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("posePlotPanel"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  auto* tools = new QHBoxLayout();
  tools->setContentsMargins(4, 2, 4, 2);
  pause_ = new QPushButton(tr("Pause"), this);
  pause_->setCheckable(true);
  pause_->setToolTip(tr("Freeze the plots; points keep being collected and appear on resume"));
  auto* reset = new QPushButton(tr("Reset zoom"), this);
  reset->setToolTip(tr("Left-drag a rectangle or use the wheel to zoom; right click zooms out"));
  auto* png = new QPushButton(tr("Export PNG..."), this);
  auto* csv = new QPushButton(tr("Export CSV..."), this);
  auto* legend = new QLabel(QStringLiteral("<span style='color:#ff8c0d'>━ estimate</span>&nbsp;&nbsp;"
                                           "<span style='color:#28a0d2'>╌ truth</span>&nbsp;&nbsp;"
                                           "<span style='color:#30b040'>┅ recorded</span>"),
                            this);
  for (QWidget* w : std::initializer_list<QWidget*>{pause_, reset, png, csv}) tools->addWidget(w);
  export_status_ = new QLabel(this);
  tools->addWidget(export_status_);
  tools->addStretch(1);
  tools->addWidget(legend);
  layout->addLayout(tools);
  connect(pause_, &QPushButton::toggled, this, &PosePlotPanel::setPaused);
  connect(reset, &QPushButton::clicked, this, &PosePlotPanel::resetZoom);
  connect(png, &QPushButton::clicked, this, [this] { exportWithDialog(true); });
  connect(csv, &QPushButton::clicked, this, [this] { exportWithDialog(false); });

  charts_ = new QWidget(this);
  auto* grid = new QGridLayout(charts_);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setSpacing(0);
  layout->addWidget(charts_, 1);
  const std::array<QPen, kSeries> pens = [] {
    QPen estimate(QColor(255, 140, 13));
    QPen truth(QColor(40, 160, 210));
    truth.setStyle(Qt::DashLine);
    QPen recorded(QColor(48, 176, 64));
    recorded.setStyle(Qt::DotLine);
    recorded.setWidth(2);
    return std::array<QPen, kSeries>{estimate, truth, recorded};
  }();
  for (int i = 0; i < kPlots; ++i) {
    Plot& plot = plots_[static_cast<std::size_t>(i)];
    plot.chart = new QChart();
    plot.chart->setTitle(QString::fromLatin1(kTitles[static_cast<std::size_t>(i)]));
    plot.chart->legend()->hide();
    plot.chart->setMargins(QMargins(2, 2, 2, 2));
    plot.chart->setBackgroundRoundness(0);
    plot.time_axis = new QValueAxis(plot.chart);
    plot.time_axis->setLabelFormat(QStringLiteral("%.0f"));
    plot.time_axis->setTickCount(4);
    plot.value_axis = new QValueAxis(plot.chart);
    plot.value_axis->setLabelFormat(QStringLiteral("%.1f"));
    plot.value_axis->setTickCount(3);
    plot.chart->addAxis(plot.time_axis, Qt::AlignBottom);
    plot.chart->addAxis(plot.value_axis, Qt::AlignLeft);
    // Drawn truth first, the estimate on top.
    for (const Series s : {Series::Truth, Series::Recorded, Series::Estimate}) {
      auto* series = new QLineSeries(plot.chart);
      series->setPen(pens[static_cast<std::size_t>(s)]);
      plot.chart->addSeries(series);
      series->attachAxis(plot.time_axis);
      series->attachAxis(plot.value_axis);
      plot.series[static_cast<std::size_t>(s)] = series;
    }
    auto* view = new ZoomableChartView(plot.chart, charts_);
    view->setRenderHint(QPainter::Antialiasing, false);
    view->setMinimumSize(120, 90);
    grid->addWidget(view, i / 3, i % 3);
  }
  auto* timer = new QTimer(this);
  connect(timer, &QTimer::timeout, this, &PosePlotPanel::flush);
  timer->start(250);
}

void PosePlotPanel::showResult(const core::FrameResult& result, const core::RecordedFrameResult* recorded) {
  const double t_s = result.timestamp_ns * 1e-9;
  if (t_s < last_time_s_) clear();  // the source restarted
  last_time_s_ = t_s;
  // Angles are unwrapped against the previous point so that yaw near 180 deg does not draw
  // a vertical line at every wrap.
  const auto unwrap = [](double value_deg, const std::optional<double>& previous_deg) {
    if (!previous_deg) return value_deg;
    return value_deg + 360.0 * std::round((*previous_deg - value_deg) / 360.0);
  };
  const auto add = [&](const core::Pose& pose, Series series) {
    const auto values = poseValues(pose);
    const auto s = static_cast<std::size_t>(series);
    const auto truth = static_cast<std::size_t>(Series::Truth);
    for (std::size_t i = 0; i < 6; ++i) {
      Plot& plot = plots_[i];
      auto& previous = plot.last[s];
      // An estimate's first angle follows the truth's branch, so the curves share one axis.
      const std::optional<double> reference = (previous || s == truth) ? previous : plot.last[truth];
      const double value = i >= 3 ? unwrap(values[i], reference) : values[i];
      previous = value;
      plot.pending[s].emplace_back(t_s, value);
    }
  };
  // The truth first: the other series take its branch of the angles.
  if (result.frame && result.frame->truth) add(result.frame->truth->pose, Series::Truth);
  if (const auto pose = result.bestPose(); pose && pose->isFinite()) add(*pose, Series::Estimate);
  // The recorded point is drawn at this frame's time, so the two estimates line up exactly.
  if (recorded && recorded->pose && recorded->pose->isFinite()) add(*recorded->pose, Series::Recorded);
}

void PosePlotPanel::clear() {
  for (auto& plot : plots_) {
    for (std::size_t s = 0; s < kSeries; ++s) {
      plot.series[s]->clear();
      plot.pending[s].clear();
      plot.last[s].reset();
    }
  }
  last_time_s_ = -1.0e300;
}

void PosePlotPanel::setPaused(bool paused) {
  paused_ = paused;
  if (pause_->isChecked() != paused) pause_->setChecked(paused);
  pause_->setText(paused ? tr("Resume") : tr("Pause"));
  if (!paused) flush();  // catch up at once
}

void PosePlotPanel::resetZoom() {
  for (auto& plot : plots_) plot.chart->zoomReset();
  // Back to following the newest points.
  const bool paused = paused_;
  paused_ = false;
  flush();
  paused_ = paused;
}

bool PosePlotPanel::isZoomed() const {
  return std::any_of(plots_.begin(), plots_.end(), [](const Plot& plot) { return plot.chart->isZoomed(); });
}

void PosePlotPanel::zoom(double factor) {
  for (auto& plot : plots_) plot.chart->zoom(factor);
}

void PosePlotPanel::flush() {
  if (paused_ || last_time_s_ < -1.0e299) return;
  const double start_s = last_time_s_ - window_s_;
  for (auto& plot : plots_) {
    for (std::size_t s = 0; s < kSeries; ++s) {
      if (!plot.pending[s].empty())
        plot.series[s]->append(QList<QPointF>(plot.pending[s].begin(), plot.pending[s].end()));
      plot.pending[s].clear();
      trim(plot.series[s], start_s);
    }
    // A zoomed chart keeps the operator's view.
    if (plot.chart->isZoomed()) continue;
    double low = std::numeric_limits<double>::infinity();
    double high = -std::numeric_limits<double>::infinity();
    for (QLineSeries* series : plot.series)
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

int PosePlotPanel::pointCount(int plot) const { return pointCount(plot, Series::Estimate); }

int PosePlotPanel::pointCount(int plot, Series series) const {
  if (plot < 0 || plot >= kPlots) return 0;
  return plots_[static_cast<std::size_t>(plot)].series[static_cast<std::size_t>(series)]->count();
}

std::vector<std::string> PosePlotPanel::csvColumns() {
  std::vector<std::string> columns{"time_s"};
  for (const char* plot : kColumnNames)
    for (const char* series : kSeriesNames) columns.push_back(std::string(plot) + "_" + series);
  return columns;
}

core::Status PosePlotPanel::exportPng(const QString& path) {
  const QPixmap pixmap = charts_->grab();
  if (pixmap.isNull() || !pixmap.save(path, "PNG"))
    return core::Status::error(path.toStdString() + ": could not write the plots' image");
  return core::Status::ok();
}

core::Status PosePlotPanel::exportCsv(const QString& path) const {
  // One row per plotted time; the series' points share the frame times they were added at.
  constexpr std::size_t kValues = static_cast<std::size_t>(kPlots * kSeries);
  std::map<double, std::array<double, kValues>> rows;
  for (std::size_t p = 0; p < plots_.size(); ++p)
    for (std::size_t s = 0; s < kSeries; ++s)
      for (const QPointF& point : plots_[p].series[s]->points()) {
        auto [it, inserted] = rows.try_emplace(point.x());
        if (inserted) it->second.fill(std::numeric_limits<double>::quiet_NaN());
        it->second[p * kSeries + s] = point.y();
      }
  auto csv = core::CsvWriter::create(path.toStdString(), csvColumns());
  if (!csv) return csv.status();
  for (const auto& [time_s, values] : rows) {
    std::vector<std::string> fields{core::formatNumber(time_s, 6)};
    for (double value : values) fields.push_back(std::isfinite(value) ? core::formatNumber(value, 6) : "nan");
    if (auto s = csv.value()->writeRow(fields); !s) return s;
  }
  return csv.value()->finish();
}

void PosePlotPanel::exportWithDialog(bool png) {
  const QString path = QFileDialog::getSaveFileName(
      this, png ? tr("Export the pose plots as PNG") : tr("Export the plotted points as CSV"),
      png ? QStringLiteral("pose-plots.png") : QStringLiteral("pose-plots.csv"),
      png ? tr("PNG images (*.png)") : tr("CSV files (*.csv)"));
  if (path.isEmpty()) return;
  const core::Status status = png ? exportPng(path) : exportCsv(path);
  export_status_->setText(status ? tr("saved %1").arg(path) : QString::fromStdString(status.message()));
  export_status_->setStyleSheet(status ? QString() : QStringLiteral("color: #d03030"));
}

}  // namespace docksight::ui
