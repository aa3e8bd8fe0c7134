#include "docksight/ui/shell/health_bar.hpp"

#include <QHBoxLayout>
#include <QLabel>

namespace docksight::ui {

HealthBar::HealthBar(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("healthBar"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 0, 4, 0);
  alarm_ = new QLabel(this);
  alarm_->setObjectName(QStringLiteral("healthAlarm"));
  QFont alarm_font = alarm_->font();
  alarm_font.setBold(true);
  alarm_->setFont(alarm_font);
  alarm_->hide();
  layout->addWidget(alarm_);
  flash_timer_.setInterval(500);
  connect(&flash_timer_, &QTimer::timeout, this, &HealthBar::flash);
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

void HealthBar::showAlarm(const QString& message) {
  alarm_->setText(message);
  alarm_->setVisible(!message.isEmpty());
  if (message.isEmpty()) {
    flash_timer_.stop();
    return;
  }
  if (!flash_timer_.isActive()) {
    flash_on_ = false;
    flash();
    flash_timer_.start();
  }
}

QString HealthBar::alarmText() const { return alarm_->isHidden() ? QString() : alarm_->text(); }

void HealthBar::flash() {
  flash_on_ = !flash_on_;
  alarm_->setStyleSheet(flash_on_ ? QStringLiteral("background: #c81e1e; color: white; padding: 0 6px")
                                  : QStringLiteral("background: white; color: #c81e1e; padding: 0 6px"));
}

QString HealthBar::text() const { return rates_->text() + QLatin1Char(' ') + stages_->text(); }

}  // namespace docksight::ui
