#include "docksight/ui/panels/manual_docking_panel.hpp"

#include <cmath>

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QKeyEvent>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace docksight::ui {

namespace {

// The presets the operator changes while flying, as the simulator names them. Values are the
// manual scenario's own (the docking scenario's conditions, 8 m out).
struct PresetSpec {
  const char* name;
  const char* title;
  double value;
  double step;
  int decimals;
};
constexpr PresetSpec kPresets[] = {
    {"start_range_m", "Start range", 8.0, 0.5, 1},    {"turbidity", "Turbidity", 0.8, 0.05, 2},
    {"depth_m", "Depth", 3.0, 1.0, 1},                {"led_current_ma", "LED current", 750.0, 25.0, 0},
    {"distractors", "Distractors", 0.0, 1.0, 0},      {"current_drift_mps", "Current drift", 0.0, 0.05, 2},
};

std::optional<core::PilotCommand> commandOfKey(int key) {
  switch (key) {
    case Qt::Key_W: return core::PilotCommand::SurgeForward;
    case Qt::Key_S: return core::PilotCommand::SurgeAstern;
    case Qt::Key_D: return core::PilotCommand::SwayStarboard;
    case Qt::Key_A: return core::PilotCommand::SwayPort;
    case Qt::Key_F: return core::PilotCommand::HeaveDown;
    case Qt::Key_R: return core::PilotCommand::HeaveUp;
    case Qt::Key_E: return core::PilotCommand::YawStarboard;
    case Qt::Key_Q: return core::PilotCommand::YawPort;
    case Qt::Key_Space: return core::PilotCommand::Stop;
    default: return std::nullopt;
  }
}

QString number(const QJsonValue& value, int decimals, const QString& unit) {
  if (!value.isDouble()) return QStringLiteral("n/a");
  return QStringLiteral("%1 %2").arg(value.toDouble(), 0, 'f', decimals).arg(unit).trimmed();
}

}  // namespace

QString summaryText(const QJsonObject& summary) {
  QStringList lines;
  lines << QStringLiteral("frames %1, duration %2")
               .arg(summary.value("frames").toInt())
               .arg(number(summary.value("duration_s"), 1, "s"));
  const QJsonObject states = summary.value("time_in_state_s").toObject();
  QStringList state_times;
  for (const char* state : {"Initializing", "Acquiring", "Tracking", "Lost"})
    state_times << QStringLiteral("%1 %2").arg(QLatin1String(state), number(states.value(QLatin1String(state)), 1, "s"));
  lines << state_times.join(QStringLiteral(", "));
  const QJsonObject error = summary.value("pose_error").toObject();
  const QJsonObject range_m = error.value("range_error_m").toObject();
  const QJsonObject range_pct = error.value("range_error_pct").toObject();
  lines << QStringLiteral("valid poses %1; range error mean %2 (%3), std %4 (%5), max %6")
               .arg(error.value("valid_poses").toInt())
               .arg(number(range_m.value("mean"), 3, "m"), number(range_pct.value("mean"), 2, "%"),
                    number(range_m.value("std"), 3, "m"), number(range_pct.value("std"), 2, "%"),
                    number(range_m.value("max_abs"), 3, "m"));
  const QJsonObject angles = error.value("std_deg").toObject();
  lines << QStringLiteral("error std: bearing %1, elevation %2, roll %3, pitch %4, yaw %5")
               .arg(number(angles.value("bearing_deg"), 2, "deg"), number(angles.value("elevation_deg"), 2, "deg"),
                    number(angles.value("roll_deg"), 2, "deg"), number(angles.value("pitch_deg"), 2, "deg"),
                    number(angles.value("yaw_deg"), 2, "deg"));
  const QJsonObject envelope = summary.value("envelope").toObject();
  lines << QStringLiteral("inside the envelope: %1 by truth, %2 by the estimate")
               .arg(number(envelope.value("inside_by_truth_s"), 1, "s"),
                    number(envelope.value("inside_by_estimate_s"), 1, "s"));
  const QJsonObject docked = summary.value("docked").toObject();
  const QJsonValue by_truth = docked.value("by_truth");
  lines << (by_truth.isBool() && by_truth.toBool()
                ? QStringLiteral("DOCKED at %1 (by truth)").arg(number(docked.value("at_s"), 1, "s"))
                : by_truth.isBool() ? QStringLiteral("not docked") : QStringLiteral("docking unknown (no truth)"));
  return lines.join('\n');
}

ManualDockingPanel::ManualDockingPanel(QWidget* parent)
    : QWidget(parent),
      envelope_(core::dockingEnvelopeParameterBinder().defaults()),
      dwell_(envelope_),
      summary_(envelope_) {
  setObjectName(QStringLiteral("manualDockingPanel"));
  setFocusPolicy(Qt::StrongFocus);
  auto* layout = new QVBoxLayout(this);

  // The keys in a wrapped line rather than the box's title, so that the dock stays narrow.
  auto* flying = new QGroupBox(tr("Flying"), this);
  auto* flying_layout = new QFormLayout(flying);
  auto* keys = new QLabel(tr("W/S surge, D/A sway, F/R heave, E/Q yaw, Space stop"), flying);
  keys->setWordWrap(true);
  flying_layout->addRow(keys);
  rates_ = new QLabel(flying);
  rates_->setObjectName(QStringLiteral("pilotRates"));
  rates_->setStyleSheet(QStringLiteral("font-family: monospace; font-size: 13px"));
  flying_layout->addRow(tr("Commanded"), rates_);
  linear_step_ = new QDoubleSpinBox(flying);
  linear_step_->setObjectName(QStringLiteral("linearStep"));
  linear_step_->setRange(0.01, 1.0);
  linear_step_->setSingleStep(0.05);
  linear_step_->setDecimals(2);
  linear_step_->setSuffix(QStringLiteral(" m/s"));
  linear_step_->setValue(stepper_.linearStep());
  yaw_step_ = new QDoubleSpinBox(flying);
  yaw_step_->setObjectName(QStringLiteral("yawStep"));
  yaw_step_->setRange(0.1, 20.0);
  yaw_step_->setSingleStep(0.5);
  yaw_step_->setDecimals(1);
  yaw_step_->setSuffix(QStringLiteral(" deg/s"));
  yaw_step_->setValue(stepper_.yawStep());
  auto* steps = new QHBoxLayout;
  steps->addWidget(linear_step_);
  steps->addWidget(yaw_step_);
  flying_layout->addRow(tr("Step per key"), steps);
  // The spin boxes keep focus after an edit; the keys go back to flying when they lose it.
  linear_step_->setFocusPolicy(Qt::ClickFocus);
  yaw_step_->setFocusPolicy(Qt::ClickFocus);
  connect(linear_step_, &QDoubleSpinBox::valueChanged, this, [this](double step) {
    stepper_.setLinearStep(step);
    showRates();
  });
  connect(yaw_step_, &QDoubleSpinBox::valueChanged, this, [this](double step) {
    stepper_.setYawStep(step);
    showRates();
  });
  layout->addWidget(flying);

  auto* envelope_box = new QGroupBox(tr("Docking envelope (estimated pose)"), this);
  auto* envelope_layout = new QHBoxLayout(envelope_box);
  light_ = new QLabel(envelope_box);
  light_->setObjectName(QStringLiteral("envelopeLight"));
  light_->setAlignment(Qt::AlignCenter);
  light_->setMinimumSize(110, 48);
  envelope_layout->addWidget(light_);
  auto* envelope_text = new QVBoxLayout;
  reason_ = new QLabel(envelope_box);
  inside_time_ = new QLabel(envelope_box);
  docked_ = new QLabel(envelope_box);
  docked_->setObjectName(QStringLiteral("dockedLabel"));
  envelope_text->addWidget(reason_);
  envelope_text->addWidget(inside_time_);
  envelope_text->addWidget(docked_);
  envelope_layout->addLayout(envelope_text, 1);
  layout->addWidget(envelope_box);

  auto* presets = new QGroupBox(tr("Scenario presets (apply while running)"), this);
  presets_ = new QFormLayout(presets);
  for (const PresetSpec& preset : kPresets)
    addPreset(QLatin1String(preset.name), tr(preset.title), preset.value, 0.0, 1000.0, preset.step, preset.decimals,
              QString());
  layout->addWidget(presets);

  auto* buttons = new QHBoxLayout;
  start_ = new QPushButton(tr("Start manual run"), this);
  start_->setObjectName(QStringLiteral("startManualRun"));
  end_ = new QPushButton(tr("End run"), this);
  end_->setObjectName(QStringLiteral("endManualRun"));
  start_->setFocusPolicy(Qt::NoFocus);
  end_->setFocusPolicy(Qt::NoFocus);
  buttons->addWidget(start_);
  buttons->addWidget(end_);
  layout->addLayout(buttons);
  connect(start_, &QPushButton::clicked, this, [this] {
    beginRun();
    Q_EMIT manualRunRequested();
  });
  connect(end_, &QPushButton::clicked, this, [this] { (void)endRun(); });

  summary_text_ = new QPlainTextEdit(this);
  summary_text_->setObjectName(QStringLiteral("runSummary"));
  summary_text_->setReadOnly(true);
  summary_text_->setFocusPolicy(Qt::ClickFocus);
  summary_text_->setPlaceholderText(tr("The run's summary appears here when the run ends."));
  summary_text_->setMaximumHeight(130);
  layout->addWidget(summary_text_);
  summary_saved_ = new QLabel(this);
  layout->addWidget(summary_saved_);
  layout->addStretch(1);

  showRates();
  showEnvelope();
}

QDoubleSpinBox* ManualDockingPanel::addPreset(const QString& name, const QString& title, double value, double min,
                                              double max, double step, int decimals, const QString& unit) {
  auto* box = new QDoubleSpinBox(this);
  box->setObjectName(QStringLiteral("preset_") + name);
  box->setRange(min, max);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  box->setValue(value);
  box->setFocusPolicy(Qt::ClickFocus);
  if (!unit.isEmpty()) box->setSuffix(QStringLiteral(" ") + unit);
  box->setKeyboardTracking(false);
  connect(box, &QDoubleSpinBox::valueChanged, this, [this, name](double v) {
    if (applying_values_) return;
    if (name == QLatin1String("distractors")) Q_EMIT sourceParameterRequested(name, QVariant::fromValue(qint64(std::lround(v))));
    else Q_EMIT sourceParameterRequested(name, v);
  });
  presets_->addRow(title, box);
  preset_boxes_[name] = box;
  return box;
}

void ManualDockingPanel::setSourceSchema(const core::ParameterSchema& schema) {
  const core::ParameterSpec* surge = core::findSpec(schema, core::kSurgeParameter);
  const core::ParameterSpec* yaw = core::findSpec(schema, core::kYawRateParameter);
  if (surge && surge->max && yaw && yaw->max) stepper_.setLimits(*surge->max, *yaw->max);
  const bool was = applying_values_;
  applying_values_ = true;
  for (auto& [name, box] : preset_boxes_) {
    const core::ParameterSpec* spec = core::findSpec(schema, name.toStdString());
    if (!spec) continue;
    // -1 means "the scenario's own" for some; the panel always sends a real value.
    box->setRange(std::max(0.0, spec->min.value_or(0.0)), spec->max.value_or(1000.0));
    if (!spec->unit.empty() && spec->unit != "blobs") box->setSuffix(QStringLiteral(" ") + QString::fromStdString(spec->unit));
    box->setToolTip(QString::fromStdString(spec->help));
  }
  applying_values_ = was;
  showRates();
}

void ManualDockingPanel::setSourceValues(const core::ParameterSet& values) {
  applying_values_ = true;
  stepper_.setRates(core::PilotRates{.surge_mps = values.getDouble(core::kSurgeParameter, rates().surge_mps),
                                     .sway_mps = values.getDouble(core::kSwayParameter, rates().sway_mps),
                                     .heave_mps = values.getDouble(core::kHeaveParameter, rates().heave_mps),
                                     .yaw_rate_dps = values.getDouble(core::kYawRateParameter, rates().yaw_rate_dps)});
  for (auto& [name, box] : preset_boxes_) {
    const std::string key = name.toStdString();
    if (!values.contains(key)) continue;
    const double value = name == QLatin1String("distractors") ? static_cast<double>(values.getInt(key, 0))
                                                              : values.getDouble(key, box->value());
    if (value >= 0.0) box->setValue(value);  // -1: the scenario's own, which the box shows
  }
  applying_values_ = false;
  showRates();
}

void ManualDockingPanel::setEnvelope(const core::DockingEnvelopeSettings& settings) {
  envelope_ = settings;
  beginRun();
}

void ManualDockingPanel::beginRun() {
  dwell_ = core::DockingDwell(envelope_);
  summary_ = core::ManualRunSummary(envelope_);
  run_active_ = true;
  summary_text_->clear();
  summary_saved_->clear();
  showEnvelope();
}

QJsonObject ManualDockingPanel::endRun() {
  const QJsonObject json = summary_.toJson();
  run_active_ = false;
  summary_text_->setPlainText(summaryText(json));
  if (!summary_directory_.isEmpty()) {
    const core::Status saved = summary_.save(summary_directory_.toStdString());
    summary_saved_->setText(saved ? tr("saved %1/%2").arg(summary_directory_, QLatin1String(core::kRunSummaryFileName))
                                  : tr("not saved: %1").arg(QString::fromStdString(saved.message())));
    summary_saved_->setStyleSheet(saved ? QString() : QStringLiteral("color: #d03030"));
  } else {
    summary_saved_->setText(tr("not saved (no summary directory)"));
  }
  Q_EMIT runEnded(json);
  return json;
}

void ManualDockingPanel::showResult(const core::FrameResult& result) {
  if (!run_active_) return;
  dwell_.update(result.timestamp_ns, result.bestPose());
  summary_.add(result);
  showEnvelope();
}

void ManualDockingPanel::command(core::PilotCommand command) {
  const core::PilotRates before = stepper_.rates();
  if (!stepper_.apply(command)) return;
  showRates();
  for (const auto& [name, value] : stepper_.changedParameters(before))
    Q_EMIT sourceParameterRequested(QString::fromStdString(name), value);
}

void ManualDockingPanel::flyFrom(QWidget* widget) {
  if (widget) widget->installEventFilter(this);
}

bool ManualDockingPanel::handleKey(QKeyEvent* event) {
  if (event->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) return false;
  const auto flying = commandOfKey(event->key());
  if (!flying) return false;
  command(*flying);
  return true;
}

void ManualDockingPanel::keyPressEvent(QKeyEvent* event) {
  if (!handleKey(event)) QWidget::keyPressEvent(event);
}

bool ManualDockingPanel::eventFilter(QObject* watched, QEvent* event) {
  // The video keeps its own keys unless a manual run is being flown.
  if (event->type() == QEvent::KeyPress && run_active_ && handleKey(static_cast<QKeyEvent*>(event))) return true;
  return QWidget::eventFilter(watched, event);
}

void ManualDockingPanel::showRates() {
  const core::PilotRates& r = stepper_.rates();
  rates_->setText(QStringLiteral("surge %1 m/s   sway %2 m/s\nheave %3 m/s   yaw %4 deg/s")
                      .arg(r.surge_mps, 5, 'f', 2)
                      .arg(r.sway_mps, 5, 'f', 2)
                      .arg(r.heave_mps, 5, 'f', 2)
                      .arg(r.yaw_rate_dps, 5, 'f', 1));
}

void ManualDockingPanel::showEnvelope() {
  const bool inside = dwell_.inside();
  light_->setText(inside ? tr("INSIDE") : tr("OUTSIDE"));
  light_->setStyleSheet(inside ? QStringLiteral("background: #20b040; color: white; font-weight: bold; border-radius: 8px")
                               : QStringLiteral("background: #505050; color: #d0d0d0; font-weight: bold; border-radius: 8px"));
  reason_->setText(inside ? tr("inside every limit") : tr("outside: %1").arg(QString::fromStdString(dwell_.last().reason)));
  inside_time_->setText(tr("inside for %1 s (total %2 s)")
                            .arg(dwell_.insideContinuously_s(), 0, 'f', 1)
                            .arg(dwell_.insideTotal_s(), 0, 'f', 1));
  docked_->setText(dwell_.docked() ? tr("DOCKED") : tr("not docked (hold %1 s within %2 m)")
                                                        .arg(envelope_.dock_hold_s, 0, 'f', 1)
                                                        .arg(envelope_.dock_range_m, 0, 'f', 2));
  docked_->setStyleSheet(dwell_.docked() ? QStringLiteral("color: #20b040; font-weight: bold; font-size: 16px") : QString());
}

QString ManualDockingPanel::valueText(const QString& key) const {
  if (key == QLatin1String("rates")) return rates_->text();
  if (key == QLatin1String("steps"))
    return QStringLiteral("%1 %2").arg(linear_step_->text(), yaw_step_->text());
  if (key == QLatin1String("light")) return dwell_.inside() ? QStringLiteral("inside") : QStringLiteral("outside");
  if (key == QLatin1String("reason")) return reason_->text();
  if (key == QLatin1String("inside_time")) return inside_time_->text();
  if (key == QLatin1String("docked")) return docked_->text();
  if (key == QLatin1String("summary")) return summary_text_->toPlainText();
  return {};
}

}  // namespace docksight::ui
