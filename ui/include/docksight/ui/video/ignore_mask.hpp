#pragma once
// The operator's ignore mask in image pixels: regions the detectors must not report (a
// reflection, the docking arm, a lamp). Drawn and erased with a round brush.
#include <QImage>
#include <QPointF>
#include <opencv2/core/mat.hpp>

namespace docksight::ui {

class IgnoreMask final {
 public:
  // Matches the frame size; a different size starts an empty mask (a new camera).
  void resize(int width_px, int height_px);
  // Paints (or, with erase, clears) a disc centred on an image point.
  void paintDisc(const QPointF& centre_px, double radius_px, bool erase);
  // Paints the capsule swept by the brush between two points (one mouse move).
  void paintStroke(const QPointF& from_px, const QPointF& to_px, double radius_px, bool erase);
  void clear();

  bool isEmpty() const;
  int width() const { return mask_.cols; }
  int height() const { return mask_.rows; }
  bool isIgnored(int x_px, int y_px) const;
  // CV_8UC1, 255 where ignored; empty when nothing is ignored (what the pipeline expects).
  cv::Mat toPipelineMask() const;
  // Translucent red where ignored, transparent elsewhere; rebuilt only after a change.
  const QImage& overlay();

 private:
  cv::Mat mask_;
  QImage overlay_;
  bool overlay_stale_ = true;
};

}  // namespace docksight::ui
