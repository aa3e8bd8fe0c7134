#pragma once
// The live frame with its overlay. Zoom with the wheel (about the cursor), pan by dragging
// (middle or right button, or left in Navigate), double-click to fit. In the mask tools the
// left button draws or erases the operator's ignore mask with a round brush; the mask is sent
// to the pipeline when a stroke ends (ignoreMaskChanged).
//
// The view keeps the newest result and converts its frame to a QImage once per painted frame
// (never per received result), into a buffer reused while the frame size stays the same.
#include <memory>

#include <QWidget>

#include "docksight/camera_model.hpp"
#include "docksight/frame_result.hpp"
#include "docksight/ui/video/frame_image.hpp"
#include "docksight/ui/video/ignore_mask.hpp"
#include "docksight/ui/video/overlay_style.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::ui {

enum class VideoTool { Navigate = 1, DrawMask, EraseMask };

class VideoView final : public QWidget {
  Q_OBJECT

 public:
  explicit VideoView(QWidget* parent = nullptr);

  void setModels(const core::CameraModel& camera, const core::UuvModel& uuv);
  // The colours and ring order of the pipeline's detectors.
  void setDetectorStyles(DetectorStyles styles);
  void showResult(std::shared_ptr<const core::FrameResult> result);
  std::shared_ptr<const core::FrameResult> result() const { return result_; }

  void setLevels(const DisplayLevels& levels);
  DisplayLevels levels() const { return levels_; }
  void setLayers(const OverlayLayers& layers);
  OverlayLayers layers() const { return layers_; }

  void setTool(VideoTool tool);
  VideoTool tool() const { return tool_; }
  void setBrushRadius(double radius_px);
  double brushRadius() const { return brush_radius_px_; }
  ui::IgnoreMask& ignoreMask() { return mask_; }  // qualified: QWidget::IgnoreMask is a RenderFlag
  void clearIgnoreMask();

  // Zoom: widget pixels per image pixel. fitToWindow() keeps fitting on resize until the
  // operator zooms or pans.
  void fitToWindow();
  void setZoom(double zoom, const QPointF& anchor_widget);
  double zoom() const { return zoom_; }
  bool isFitting() const { return fitting_; }
  QPointF imageToWidget(const QPointF& image_point) const;
  QPointF widgetToImage(const QPointF& widget_point) const;

  QSize imageSize() const { return image_size_; }
  std::uint64_t paintedFrames() const { return painted_frames_; }

  QSize sizeHint() const override { return {800, 600}; }

 Q_SIGNALS:
  void ignoreMaskChanged();
  // The image pixel under the cursor and its raw value (NaN outside the image).
  void hovered(QPointF image_px, double value);
  void zoomChanged(double zoom);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  QTransform imageToWidgetTransform() const;
  void applyFit();
  double pixelValue(const QPointF& image_point) const;

  std::shared_ptr<const core::FrameResult> result_;
  core::FramePtr converted_frame_;  // the frame image_ holds, to skip reconversion
  DisplayLevels converted_levels_;
  FrameImage image_;
  QSize image_size_;
  core::CameraModel camera_;
  core::UuvModel uuv_;
  DisplayLevels levels_;
  OverlayLayers layers_;
  DetectorStyles detector_styles_;
  ui::IgnoreMask mask_;
  VideoTool tool_ = VideoTool::Navigate;
  double brush_radius_px_ = 20.0;

  double zoom_ = 1.0;
  QPointF offset_;  // widget position of image point (0, 0)
  bool fitting_ = true;
  bool panning_ = false;
  bool stroking_ = false;
  QPointF last_mouse_;
  QPointF last_stroke_image_;
  std::uint64_t painted_frames_ = 0;
};

}  // namespace docksight::ui
