#pragma once
// The 3-D view: the docking camera and its field of view, the UUV (hull and LEDs) at the
// estimated pose, the true pose as a translucent ghost when the source knows it, the trails of
// both, and the position uncertainty as the 2-sigma ellipsoid of the pose covariance. World
// axes are the camera's (xi forward, mu right, nu down), so up on screen is -nu.
//
// Mouse: left drag orbits, right or middle drag (or shift + left) pans, the wheel zooms.
// Preset views: oblique, from the camera, side, top, fit.
#include <array>
#include <cstddef>
#include <memory>

#include "docksight/camera_model.hpp"
#include "docksight/frame_result.hpp"
#include "docksight/ui/scene/vtk_render_widget.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::ui {

enum class ScenePreset { Oblique = 1, FromCamera, Side, Top, Fit };

class SceneView final : public VtkRenderWidget {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  void setModels(const core::CameraModel& camera, const core::UuvModel& uuv);
  void showResult(const core::FrameResult& result);
  void setPreset(ScenePreset preset);
  // The preset last chosen (the console remembers it).
  ScenePreset preset() const;
  void clearTrails();

  // What the scene shows, for tests and the status line.
  bool uuvShown() const;
  bool ghostShown() const;
  bool ellipsoidShown() const;
  bool homingRayShown() const;
  std::size_t trailPoints() const;
  // Semi-axes (m) of the drawn uncertainty ellipsoid, largest first; zeros when hidden.
  std::array<double, 3> ellipsoidSemiAxes_m() const;

  QSize sizeHint() const override { return {640, 480}; }

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  struct Scene;
  std::unique_ptr<Scene> scene_;
  Qt::MouseButton dragging_ = Qt::NoButton;
  bool panning_ = false;
  QPointF last_mouse_;
};

}  // namespace docksight::ui
