#pragma once
// Draws what a frame produced over the video: detections (each detector in its colour),
// identified LED ids, regions of interest, tracks, the UUV model
// reprojected from the best pose and, optionally, every detector's raw candidates and the true
// LED positions. Drawn in widget coordinates so that marks keep their size at any zoom.
#include <QColor>
#include <QTransform>

#include "docksight/camera_model.hpp"
#include "docksight/frame_result.hpp"
#include "docksight/ui/video/overlay_style.hpp"
#include "docksight/uuv_model.hpp"

class QPainter;

namespace docksight::ui {

class OverlayPainter final {
 public:
  // `image_to_widget` maps image pixel coordinates (pixel centres at integer + 0.5 offsets
  // handled by the caller) to widget coordinates; `scale` is its zoom factor.
  OverlayPainter(QPainter& painter, const QTransform& image_to_widget, const DetectorStyles& styles);

  void paint(const core::FrameResult& result, const core::CameraModel& camera, const core::UuvModel& uuv,
             const OverlayLayers& layers);

 private:
  void paintRegions(const core::FrameResult& result);
  void paintCandidates(const core::FrameResult& result);
  void paintDetections(const core::FrameResult& result);
  void paintTracks(const core::FrameResult& result);
  void paintIdentities(const core::FrameResult& result, const core::UuvModel& uuv);
  void paintModel(const core::Pose& pose, const core::CameraModel& camera, const core::UuvModel& uuv,
                  const QColor& colour);
  void paintTruth(const core::FrameResult& result);
  QPointF toWidget(double x_px, double y_px) const;
  double radiusFor(double area_px) const;

  QPainter& painter_;
  QTransform transform_;
  const DetectorStyles& styles_;
  double scale_ = 1.0;
};

}  // namespace docksight::ui
