#pragma once
// The manual docking dock: the operator flies the simulated UUV (scenario `manual`) by
// keyboard while the full pipeline tracks it. Keys, with the panel or the video focused:
// W/S surge forward/astern, D/A sway starboard/port, F/R heave down/up, E/Q yaw
// starboard/port, Space every rate to zero; each press changes a rate by the step shown.
// Scenario presets (start range, turbidity, depth, LED current, distractors, current drift)
// apply while running. The envelope light says whether the estimated pose is inside the
// docking envelope (and which limit it breaks when not), for how long, and DOCKED once docked.
// "End run" shows the run's summary and saves run_summary.json in the summary directory.
//
// The panel only asks: MainWindow turns sourceParameterRequested() into the runner's
// setParameter("simulator", ...) and manualRunRequested() into a run of the simulator in
// scenario manual. Rates, the envelope and the summary are core's (PilotRateStepper,
// DockingDwell, ManualRunSummary).
#include <map>
#include <optional>

#include <QJsonObject>
#include <QVariant>
#include <QWidget>

#include "docksight/docking/docking_envelope.hpp"
#include "docksight/docking/manual_run_summary.hpp"
#include "docksight/docking/pilot_commands.hpp"
#include "docksight/frame_result.hpp"
#include "docksight/parameters.hpp"

class QDoubleSpinBox;
class QFormLayout;
class QKeyEvent;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QSpinBox;

namespace docksight::ui {

class ManualDockingPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit ManualDockingPanel(QWidget* parent = nullptr);

  // The simulator's schema: the presets' ranges and the rates' limits come from it.
  void setSourceSchema(const core::ParameterSchema& schema);
  // The simulator's current values (a run started elsewhere, e.g. from the command line): the
  // rates and presets shown follow them without sending anything.
  void setSourceValues(const core::ParameterSet& values);
  void setEnvelope(const core::DockingEnvelopeSettings& settings);
  const core::DockingEnvelopeSettings& envelope() const { return envelope_; }

  // Where End run saves run_summary.json; empty: not saved.
  void setSummaryDirectory(const QString& directory) { summary_directory_ = directory; }
  QString summaryDirectory() const { return summary_directory_; }

  // A new run: the summary and the envelope's dwell start again.
  void beginRun();
  bool runActive() const { return run_active_; }
  // Ends the run: shows the summary, saves it when a directory is set, emits runEnded().
  QJsonObject endRun();

  void showResult(const core::FrameResult& result);
  // A flying command as a key press gives it (the keyboard handler and a gamepad call this).
  void command(core::PilotCommand command);
  // Lets `widget` (the video) fly the UUV too while a run is active.
  void flyFrom(QWidget* widget);

  const core::PilotRates& rates() const { return stepper_.rates(); }
  const core::DockingDwell& dwell() const { return dwell_; }
  // Texts by key, for tests and tooltips: rates, steps, light ("inside"/"outside"), reason,
  // inside_time, docked, summary.
  QString valueText(const QString& key) const;

 Q_SIGNALS:
  void sourceParameterRequested(const QString& name, const QVariant& value);
  void manualRunRequested();
  void runEnded(const QJsonObject& summary);

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  bool handleKey(QKeyEvent* event);
  void showRates();
  void showEnvelope();
  QDoubleSpinBox* addPreset(const QString& name, const QString& title, double value, double min, double max,
                            double step, int decimals, const QString& unit);

  core::PilotRateStepper stepper_;
  core::DockingEnvelopeSettings envelope_;
  core::DockingDwell dwell_;
  core::ManualRunSummary summary_;
  bool run_active_ = false;
  QString summary_directory_;
  bool applying_values_ = false;

  QLabel* rates_ = nullptr;
  QDoubleSpinBox* linear_step_ = nullptr;
  QDoubleSpinBox* yaw_step_ = nullptr;
  QLabel* light_ = nullptr;
  QLabel* reason_ = nullptr;
  QLabel* inside_time_ = nullptr;
  QLabel* docked_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* end_ = nullptr;
  QPlainTextEdit* summary_text_ = nullptr;
  QLabel* summary_saved_ = nullptr;
  QFormLayout* presets_ = nullptr;
  std::map<QString, QDoubleSpinBox*> preset_boxes_;
};

// The summary as the panel shows it: one line per figure.
QString summaryText(const QJsonObject& summary);

}  // namespace docksight::ui
