#pragma once
// The exposure dock: automatic (the tracker's controller) or manual; the manual exposure on a
// logarithmic slider and in a field (us), and the gain (dB); the values the camera actually
// applied to the frame shown, what the tracker asked for next, and the controller's target band
// for the largest tracked blob against the blob it saw.
#include <QWidget>

#include "docksight/frame_result.hpp"
#include "docksight/interfaces/frame_source.hpp"
#include "docksight/ui/panels/log_scale.hpp"

class QDoubleSpinBox;
class QLabel;
class QRadioButton;
class QSlider;

namespace docksight::ui {

class ExposurePanel final : public QWidget {
  Q_OBJECT

 public:
  explicit ExposurePanel(QWidget* parent = nullptr);

  // The source's limits; a source without exposure (gain) control disables that control.
  void setCapabilities(const core::SourceCapabilities& capabilities);
  // The controller's blob-area band (tracker exposure_low_area_px .. exposure_high_area_px).
  void setTargetBand(double low_area_px, double high_area_px);
  void showResult(const core::FrameResult& result);

  // Shows the mode without emitting (the pipeline's mode at start).
  void setManual(bool manual);
  bool isManual() const;
  double manualExposureUs() const;
  double manualGainDb() const;
  // Operator actions, also what the widgets do (tests drive these).
  void requestManual(bool manual);
  void requestExposure(double exposure_us);
  void requestGain(double gain_db);

  QString valueText(const QString& key) const;  // applied, gain, command, blob, band

 Q_SIGNALS:
  void manualModeRequested(bool manual);
  void manualExposureRequested(double exposure_us);
  void manualGainRequested(double gain_db);

 private:
  void updateEnabled();
  void showExposure(double exposure_us);

  QRadioButton* auto_ = nullptr;
  QRadioButton* manual_ = nullptr;
  QSlider* slider_ = nullptr;
  QDoubleSpinBox* exposure_ = nullptr;
  QDoubleSpinBox* gain_ = nullptr;
  QLabel* applied_ = nullptr;
  QLabel* applied_gain_ = nullptr;
  QLabel* command_ = nullptr;
  QLabel* blob_ = nullptr;
  QLabel* band_ = nullptr;
  QLabel* note_ = nullptr;
  LogScale scale_{1.0, 1.0e6, 1000};
  core::SourceCapabilities capabilities_;
  double band_low_px_ = 0.0;
  double band_high_px_ = 0.0;
  double last_applied_us_ = 0.0;
  double last_applied_gain_db_ = 0.0;
};

}  // namespace docksight::ui
