#pragma once
// Transport controls of a replay (ReplayController): play, pause, step one frame, a slider over
// the frame index (releasing it seeks: the tracker starts fresh at that frame), the speed
// (0.25x to 8x of the recorded pace, or as fast as possible) and re-process with the current
// settings; and the difference readout against the recording's own results: for the current
// frame the position (m) and attitude (deg) differences and whether the states agree, over the
// run the frames compared, the largest position difference and the state disagreements.
#include <QTimer>
#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;
class QSlider;

namespace docksight::ui {

class ReplayController;

class ReplayPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit ReplayPanel(ReplayController* controller, QWidget* parent = nullptr);

  QPushButton* playButton() const { return play_; }
  QPushButton* pauseButton() const { return pause_; }
  QPushButton* stepButton() const { return step_; }
  QPushButton* reprocessButton() const { return reprocess_; }
  QSlider* slider() const { return slider_; }
  QComboBox* speedBox() const { return speed_; }
  QLabel* differenceLabel() const { return difference_; }
  // Brings the readout up to date (on a timer; tests call it).
  void refresh();

 Q_SIGNALS:
  void openRequested();

 private:
  ReplayController* controller_;
  QPushButton* open_ = nullptr;
  QPushButton* play_ = nullptr;
  QPushButton* pause_ = nullptr;
  QPushButton* step_ = nullptr;
  QPushButton* reprocess_ = nullptr;
  QSlider* slider_ = nullptr;
  QComboBox* speed_ = nullptr;
  QLabel* position_ = nullptr;
  QLabel* difference_ = nullptr;
  QLabel* message_ = nullptr;
  QTimer timer_;
};

}  // namespace docksight::ui
