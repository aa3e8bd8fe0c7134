#include "docksight/ui/panels/replay_panel.hpp"

#include <algorithm>
#include <initializer_list>

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include "docksight/ui/session/replay_controller.hpp"

namespace docksight::ui {

ReplayPanel::ReplayPanel(ReplayController* controller, QWidget* parent) : QWidget(parent), controller_(controller) {
  setObjectName(QStringLiteral("replayPanel"));
  auto* layout = new QVBoxLayout(this);
  auto* buttons = new QHBoxLayout();
  open_ = new QPushButton(tr("Open..."), this);
  play_ = new QPushButton(tr("▶ Play"), this);
  pause_ = new QPushButton(tr("❚❚ Pause"), this);
  step_ = new QPushButton(tr("Step"), this);
  step_->setToolTip(tr("Pause and process exactly one more frame"));
  speed_ = new QComboBox(this);
  for (double multiplier : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0})
    speed_->addItem(QStringLiteral("%1x").arg(multiplier), multiplier);
  speed_->addItem(tr("as fast as possible"), 0.0);
  speed_->setCurrentIndex(2);
  reprocess_ = new QPushButton(tr("Re-process"), this);
  reprocess_->setToolTip(tr("Run the recording again from its first frame with the current plugins and parameter values"));
  // Two rows, so that the dock stays narrow enough to share a column with the others.
  for (QWidget* w : std::initializer_list<QWidget*>{play_, pause_, step_, speed_}) buttons->addWidget(w);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  auto* recording_buttons = new QHBoxLayout();
  for (QWidget* w : std::initializer_list<QWidget*>{open_, reprocess_}) recording_buttons->addWidget(w);
  recording_buttons->addStretch(1);
  layout->addLayout(recording_buttons);

  auto* seek_row = new QHBoxLayout();
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("replaySlider"));
  slider_->setToolTip(tr("Seek: the replay restarts at that frame and the tracker starts fresh there"));
  position_ = new QLabel(QStringLiteral("-"), this);
  position_->setMinimumWidth(140);
  seek_row->addWidget(slider_, 1);
  seek_row->addWidget(position_);
  layout->addLayout(seek_row);

  difference_ = new QLabel(this);
  difference_->setObjectName(QStringLiteral("replayDifference"));
  difference_->setTextFormat(Qt::PlainText);
  difference_->setWordWrap(true);
  layout->addWidget(difference_);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: #d03030"));
  layout->addWidget(message_);
  layout->addStretch(1);

  connect(open_, &QPushButton::clicked, this, &ReplayPanel::openRequested);
  connect(play_, &QPushButton::clicked, controller_, &ReplayController::play);
  connect(pause_, &QPushButton::clicked, controller_, &ReplayController::pause);
  connect(step_, &QPushButton::clicked, controller_, &ReplayController::stepFrame);
  connect(speed_, &QComboBox::activated, this,
          [this](int index) { controller_->setSpeed(speed_->itemData(index).toDouble()); });
  const auto report = [this](const core::Status& status) {
    message_->setText(status ? QString() : QString::fromStdString(status.message()));
  };
  connect(reprocess_, &QPushButton::clicked, this, [this, report] { report(controller_->reprocess()); });
  // A seek restarts processing, so it happens when the slider is let go (or moved by keys),
  // not at every pixel of a drag.
  connect(slider_, &QSlider::sliderReleased, this, [this, report] { report(controller_->seek(slider_->value())); });
  connect(slider_, &QSlider::actionTriggered, this, [this, report](int action) {
    if (action == QAbstractSlider::SliderMove) return;
    QTimer::singleShot(0, this, [this, report] { report(controller_->seek(slider_->value())); });
  });
  connect(controller_, &ReplayController::positionChanged, this, [this](int index) {
    if (!slider_->isSliderDown()) slider_->setValue(index);
    refresh();
  });
  connect(controller_, &ReplayController::stateChanged, this, &ReplayPanel::refresh);
  connect(controller_, &ReplayController::opened, this, [this] {
    message_->clear();
    refresh();
  });
  connect(controller_, &ReplayController::closed, this, &ReplayPanel::refresh);
  connect(controller_, &ReplayController::failed, message_, &QLabel::setText);
  timer_.setInterval(500);
  connect(&timer_, &QTimer::timeout, this, &ReplayPanel::refresh);
  timer_.start();
  refresh();
}

void ReplayPanel::refresh() {
  const bool active = controller_->isActive();
  for (QWidget* w : std::initializer_list<QWidget*>{play_, pause_, step_, speed_, reprocess_, slider_})
    w->setEnabled(active);
  if (!active) {
    position_->setText(tr("no recording"));
    difference_->setText(tr("Open a recording (File > Open recording...) to replay it."));
    return;
  }
  play_->setEnabled(controller_->isPaused());
  pause_->setEnabled(!controller_->isPaused());
  slider_->setRange(0, std::max(0, controller_->frameCount() - 1));
  const double speed = controller_->speed();
  for (int i = 0; i < speed_->count(); ++i)
    if (speed_->itemData(i).toDouble() == speed) speed_->setCurrentIndex(i);
  const int index = controller_->currentIndex();
  position_->setText(tr("frame %1 / %2%3")
                         .arg(index < 0 ? QStringLiteral("-") : QString::number(index + 1))
                         .arg(controller_->frameCount())
                         .arg(controller_->isPaused() ? tr("  (paused)") : QString()));
  if (!controller_->recorded()) {
    difference_->setText(tr("The recording has no results.csv: nothing to compare with."));
    return;
  }
  const ReplayController::Difference d = controller_->difference();
  QString current = tr("this frame: —");
  if (d.last) {
    current = tr("frame %1: position %2, attitude %3, state %4")
                  .arg(d.last->frame)
                  .arg(d.last->position_m ? QStringLiteral("%1 m").arg(*d.last->position_m, 0, 'f', 4) : tr("n/a"))
                  .arg(d.last->attitude_deg ? QStringLiteral("%1 deg").arg(*d.last->attitude_deg, 0, 'f', 3)
                                            : tr("n/a"))
                  .arg(d.last->state_agrees ? tr("agrees (%1)").arg(QString::fromStdString(d.last->new_state))
                                            : tr("%1 now, %2 recorded")
                                                  .arg(QString::fromStdString(d.last->new_state),
                                                       QString::fromStdString(d.last->recorded_state)));
  }
  difference_->setText(tr("New vs recorded — %1\nRun: %2 frames compared, max position difference %3 m "
                          "(frame %4), max attitude %5 deg, %6 state disagreements")
                           .arg(current)
                           .arg(d.run.frames_compared)
                           .arg(d.run.max_position_m, 0, 'f', 4)
                           .arg(d.run.max_position_frame)
                           .arg(d.run.max_attitude_deg, 0, 'f', 3)
                           .arg(d.run.state_disagreements));
}

}  // namespace docksight::ui
