#pragma once
// The video dock: the VideoView with its tools: zoom (fit, 1:1), display levels (black and
// white points in raw pixel units, full range or stretched to the frame), overlay layers, and
// the ignore-mask tools (navigate, draw, erase, brush size, clear).
#include <memory>

#include <QWidget>

#include "docksight/frame_result.hpp"
#include "docksight/ui/video/video_view.hpp"

class QLabel;
class QSpinBox;
class QToolBar;
class QAction;

namespace docksight::ui {

class VideoPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit VideoPanel(QWidget* parent = nullptr);

  VideoView* view() const { return view_; }
  void setModels(const core::CameraModel& camera, const core::UuvModel& uuv);
  void showResult(std::shared_ptr<const core::FrameResult> result);

  // Display levels from the current frame's histogram / its full scale.
  void stretchLevels();
  void fullRangeLevels();

 private:
  void buildToolBar();
  void onLevelsEdited();
  void onHovered(QPointF image_px, double value);
  void updateInfo();

  VideoView* view_ = nullptr;
  QToolBar* tool_bar_ = nullptr;
  QSpinBox* black_ = nullptr;
  QSpinBox* white_ = nullptr;
  QSpinBox* brush_ = nullptr;
  QLabel* info_ = nullptr;
  QLabel* cursor_ = nullptr;
  double full_scale_ = 0.0;   // of the last frame; a change resets the levels
  bool user_levels_ = false;  // the operator set levels; keep them across frames
};

}  // namespace docksight::ui
