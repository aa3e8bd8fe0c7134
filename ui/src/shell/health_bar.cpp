#include "docksight/ui/shell/health_bar.hpp"

#include <QHBoxLayout>
#include <QLabel>

namespace docksight::ui {

HealthBar::HealthBar(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("healthBar"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 0, 4, 0);
  rates_ = new QLabel(tr("pipeline not running"), this);
  rates_->setObjectName(QStringLiteral("healthRates"));
  stages_ = new QLabel(this);
  stages_->setObjectName(QStringLiteral("healthStages"));
  stages_->setStyleSheet(QStringLiteral("color: palette(mid)"));
  layout->addWidget(rates_);
  layout->addSpacing(16);
  layout->addWidget(stages_, 1);
}

void HealthBar::showCounters(const core::RunnerCounters& counters, double view_fps) {
  const bool dropping = counters.frames_dropped > last_dropped_;
  last_dropped_ = counters.frames_dropped;
  // Errors: the source's failures and timeouts, and frames no stage could use.
  const std::uint64_t errors = counters.acquisition_errors + counters.frames_refused;
  rates_->setText(tr("acquired %1 fps  processed %2 fps  view %3 fps  dropped %4  errors %5  latency %6 ms")
                      .arg(counters.acquisition_fps, 0, 'f', 1)
                      .arg(counters.processing_fps, 0, 'f', 1)
                      .arg(view_fps, 0, 'f', 1)
                      .arg(counters.frames_dropped)
                      .arg(errors)
                      .arg(counters.last_latency_us / 1000.0, 0, 'f', 1));
  // A source that keeps its own health (a camera) says whether it answers and what it lost.
  const core::SourceHealth& source = counters.source;
  if (source.reported || !source.connected)
    rates_->setText(rates_->text() + tr("  source: %1").arg(QString::fromStdString(core::healthSummary(source))));
  rates_->setStyleSheet(dropping || errors > 0 || !source.connected ? QStringLiteral("color: #d03030") : QString());
  QStringList stages;
  for (const auto& [stage, duration_us] : counters.stage_us)
    stages << QStringLiteral("%1 %2 ms").arg(QString::fromStdString(stage)).arg(duration_us / 1000.0, 0, 'f', 2);
  stages_->setText(stages.join(QStringLiteral("  ")));
}

QString HealthBar::text() const { return rates_->text() + QLatin1Char(' ') + stages_->text(); }

}  // namespace docksight::ui
