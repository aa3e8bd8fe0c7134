#include "docksight/ui/panels/exposure_panel.hpp"

#include <algorithm>
#include <cmath>

#include <QButtonGroup>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QRadioButton>
#include <QSlider>
#include <QVBoxLayout>

namespace docksight::ui {

namespace {

QString microseconds(double exposure_us) {
  if (!std::isfinite(exposure_us)) return QStringLiteral("—");
  if (exposure_us >= 1.0e5) return QStringLiteral("%1 ms").arg(exposure_us / 1000.0, 0, 'f', 0);
  if (exposure_us >= 1.0e3) return QStringLiteral("%1 ms").arg(exposure_us / 1000.0, 0, 'f', 2);
  return QStringLiteral("%1 us").arg(exposure_us, 0, 'f', 1);
}

}  // namespace

ExposurePanel::ExposurePanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("exposurePanel"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);

  auto* modes = new QHBoxLayout();
  auto_ = new QRadioButton(tr("Auto (tracker)"), this);
  auto_->setObjectName(QStringLiteral("exposureAuto"));
  manual_ = new QRadioButton(tr("Manual"), this);
  manual_->setObjectName(QStringLiteral("exposureManual"));
  auto* group = new QButtonGroup(this);
  group->addButton(auto_);
  group->addButton(manual_);
  auto_->setChecked(true);
  modes->addWidget(auto_);
  modes->addWidget(manual_);
  modes->addStretch(1);
  layout->addLayout(modes);
  connect(manual_, &QRadioButton::toggled, this, [this](bool on) { requestManual(on); });

  auto* form = new QFormLayout();
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("exposureSlider"));
  slider_->setRange(0, scale_.steps());
  slider_->setToolTip(tr("Exposure, logarithmic"));
  exposure_ = new QDoubleSpinBox(this);
  exposure_->setObjectName(QStringLiteral("exposureField"));
  exposure_->setDecimals(1);
  exposure_->setSuffix(tr(" us"));
  exposure_->setKeyboardTracking(false);
  exposure_->setRange(1.0, 1.0e6);
  exposure_->setMinimumWidth(110);
  slider_->setMinimumWidth(120);
  exposure_->setValue(10000.0);
  form->addRow(tr("Exposure"), exposure_);
  form->addRow(QString(), slider_);
  gain_ = new QDoubleSpinBox(this);
  gain_->setObjectName(QStringLiteral("gainField"));
  gain_->setDecimals(1);
  gain_->setSuffix(tr(" dB"));
  gain_->setKeyboardTracking(false);
  form->addRow(tr("Gain"), gain_);
  connect(slider_, &QSlider::valueChanged, this, [this](int step) {
    if (!isManual()) return;
    requestExposure(scale_.fromStep(step));
  });
  connect(exposure_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
    if (!isManual()) return;
    requestExposure(value);
  });
  connect(gain_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
    if (!isManual()) return;
    requestGain(value);
  });

  const auto addValue = [&](const QString& key, const QString& title) {
    auto* label = new QLabel(QStringLiteral("—"), this);
    label->setObjectName(QStringLiteral("exposure_") + key);
    form->addRow(title, label);
    return label;
  };
  applied_ = addValue(QStringLiteral("applied"), tr("Applied exposure"));
  applied_gain_ = addValue(QStringLiteral("gain"), tr("Applied gain"));
  command_ = addValue(QStringLiteral("command"), tr("Tracker asks for"));
  blob_ = addValue(QStringLiteral("blob"), tr("Largest tracked blob"));
  band_ = addValue(QStringLiteral("band"), tr("Target band"));
  layout->addLayout(form);
  note_ = new QLabel(this);
  note_->setObjectName(QStringLiteral("exposureNote"));
  note_->setWordWrap(true);
  layout->addWidget(note_);
  layout->addStretch(1);
  setCapabilities(core::SourceCapabilities{.live = true, .exposure_control = true, .gain_control = true,
                                           .ground_truth = false, .exposure_min_us = 1.0, .exposure_max_us = 1.0e6,
                                           .gain_min_db = 0.0, .gain_max_db = 24.0, .frame_rate_hz = 0.0});
}

void ExposurePanel::setCapabilities(const core::SourceCapabilities& capabilities) {
  capabilities_ = capabilities;
  const double min_us = std::max(capabilities.exposure_min_us, 1e-3);
  const double max_us = std::max(capabilities.exposure_max_us, min_us * 1.001);
  scale_ = LogScale(min_us, max_us, 1000);
  const QSignalBlocker block_exposure(exposure_);
  const QSignalBlocker block_gain(gain_);
  exposure_->setRange(min_us, max_us);
  gain_->setRange(capabilities.gain_min_db, std::max(capabilities.gain_max_db, capabilities.gain_min_db));
  QStringList notes;
  if (!capabilities.exposure_control) notes << tr("This source has no exposure control.");
  if (!capabilities.gain_control) notes << tr("This source has no gain control.");
  note_->setText(notes.join(QLatin1Char(' ')));
  updateEnabled();
}

void ExposurePanel::setTargetBand(double low_area_px, double high_area_px) {
  band_low_px_ = low_area_px;
  band_high_px_ = high_area_px;
  band_->setText(tr("%1 – %2 px").arg(low_area_px, 0, 'f', 0).arg(high_area_px, 0, 'f', 0));
}

bool ExposurePanel::isManual() const { return manual_->isChecked(); }
double ExposurePanel::manualExposureUs() const { return exposure_->value(); }
double ExposurePanel::manualGainDb() const { return gain_->value(); }

void ExposurePanel::setManual(bool manual) {
  const QSignalBlocker block_auto(auto_);
  const QSignalBlocker block_manual(manual_);
  (manual ? manual_ : auto_)->setChecked(true);
  updateEnabled();
}

void ExposurePanel::updateEnabled() {
  const bool manual = isManual();
  slider_->setEnabled(manual && capabilities_.exposure_control);
  exposure_->setEnabled(manual && capabilities_.exposure_control);
  gain_->setEnabled(manual && capabilities_.gain_control);
  manual_->setEnabled(capabilities_.exposure_control || capabilities_.gain_control);
}

void ExposurePanel::showExposure(double exposure_us) {
  const QSignalBlocker block_slider(slider_);
  const QSignalBlocker block_field(exposure_);
  slider_->setValue(scale_.toStep(exposure_us));
  exposure_->setValue(exposure_us);
}

void ExposurePanel::requestManual(bool manual) {
  setManual(manual);
  Q_EMIT manualModeRequested(manual);
  if (manual) {
    // Manual starts where the camera is, so switching does not jolt the image.
    const double start_us = last_applied_us_ > 0.0 ? last_applied_us_ : exposure_->value();
    showExposure(std::clamp(start_us, exposure_->minimum(), exposure_->maximum()));
    {
      const QSignalBlocker block_gain(gain_);
      gain_->setValue(last_applied_gain_db_);
    }
    if (capabilities_.exposure_control) Q_EMIT manualExposureRequested(exposure_->value());
    if (capabilities_.gain_control) Q_EMIT manualGainRequested(gain_->value());
  }
}

void ExposurePanel::requestExposure(double exposure_us) {
  if (!std::isfinite(exposure_us)) return;
  showExposure(std::clamp(exposure_us, exposure_->minimum(), exposure_->maximum()));
  Q_EMIT manualExposureRequested(exposure_->value());
}

void ExposurePanel::requestGain(double gain_db) {
  if (!std::isfinite(gain_db)) return;
  {
    const QSignalBlocker block_gain(gain_);
    gain_->setValue(gain_db);
  }
  Q_EMIT manualGainRequested(gain_->value());
}

void ExposurePanel::showResult(const core::FrameResult& result) {
  last_applied_us_ = result.exposure_us;
  last_applied_gain_db_ = std::isfinite(result.gain_db) ? result.gain_db : 0.0;
  // A video file or image folder does not know what its frames were taken with (NaN).
  applied_->setText(std::isfinite(result.exposure_us) ? microseconds(result.exposure_us) : tr("unknown"));
  applied_gain_->setText(std::isfinite(result.gain_db) ? QStringLiteral("%1 dB").arg(result.gain_db, 0, 'f', 1)
                                                       : tr("unknown"));
  command_->setText(result.exposure_command_us ? microseconds(*result.exposure_command_us) : tr("hold"));
  // The band in force is the controller's, and a live change of it shows with the next frame.
  if (result.exposure_band_high_px > 0.0 &&
      (result.exposure_band_low_px != band_low_px_ || result.exposure_band_high_px != band_high_px_))
    setTargetBand(result.exposure_band_low_px, result.exposure_band_high_px);
  if (result.blob_area_px > 0.0) {
    const bool inside = result.blob_area_px >= band_low_px_ && result.blob_area_px <= band_high_px_;
    const QString where = band_high_px_ <= 0.0 ? QString()
                          : inside                ? tr(" (in band)")
                          : result.blob_area_px < band_low_px_ ? tr(" (small: exposure up)")
                                                               : tr(" (large: exposure down)");
    blob_->setText(tr("%1 px%2").arg(result.blob_area_px, 0, 'f', 0).arg(where));
    blob_->setStyleSheet(inside ? QStringLiteral("color: #2a9d4a") : QStringLiteral("color: #d08a1a"));
  } else {
    blob_->setText(tr("none"));
    blob_->setStyleSheet(QString());
  }
  // In auto the controls follow what the camera does.
  if (!isManual()) {
    if (result.exposure_us > 0.0) showExposure(result.exposure_us);
    const QSignalBlocker block_gain(gain_);
    if (std::isfinite(result.gain_db)) gain_->setValue(result.gain_db);
  }
}

QString ExposurePanel::valueText(const QString& key) const {
  if (key == QLatin1String("applied")) return applied_->text();
  if (key == QLatin1String("gain")) return applied_gain_->text();
  if (key == QLatin1String("command")) return command_->text();
  if (key == QLatin1String("blob")) return blob_->text();
  if (key == QLatin1String("band")) return band_->text();
  return {};
}

}  // namespace docksight::ui
