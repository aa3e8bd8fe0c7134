#pragma once
// The 3-D dock: the SceneView with its preset views, a trail reset and a legend.
#include <QWidget>

#include "docksight/frame_result.hpp"
#include "docksight/ui/scene/scene_view.hpp"

class QLabel;

namespace docksight::ui {

class ScenePanel final : public QWidget {
  Q_OBJECT

 public:
  explicit ScenePanel(QWidget* parent = nullptr);

  SceneView* view() const { return view_; }
  void setModels(const core::CameraModel& camera, const core::UuvModel& uuv);
  void showResult(const core::FrameResult& result);

 private:
  SceneView* view_ = nullptr;
  QLabel* legend_ = nullptr;
};

}  // namespace docksight::ui
