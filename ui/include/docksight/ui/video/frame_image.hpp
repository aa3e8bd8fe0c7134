#pragma once
// Turns a frame (mono8, mono16 or BGR8) into the image the video view paints, with the
// operator's display levels (contrast). The output buffer and the lookup table are reused from
// frame to frame: a 1392x1040 frame at 25 fps must not cost an allocation per frame.
#include <cstdint>
#include <vector>

#include <QImage>
#include <opencv2/core/mat.hpp>

#include "docksight/frame.hpp"

namespace docksight::ui {

// Pixel values (in the frame's own units) shown as black and as white.
struct DisplayLevels final {
  double black = 0.0;
  double white = 255.0;

  bool operator==(const DisplayLevels&) const = default;
};

// 0 to the frame's full scale (2^significant_bits - 1).
DisplayLevels fullRangeLevels(const core::Frame& frame);
// Levels that stretch the frame's own histogram: black at `low_fraction` of the pixels, white
// at `high_fraction` (e.g. 0.01 and 0.9999). Never returns white <= black.
DisplayLevels stretchedLevels(const cv::Mat& image, double low_fraction, double high_fraction);

class FrameImage final {
 public:
  // Converts `image` (CV_8UC1, CV_16UC1 or CV_8UC3 BGR) into an RGB32 QImage of the same size.
  // An unsupported or empty image gives a null QImage.
  const QImage& convert(const cv::Mat& image, const DisplayLevels& levels);
  const QImage& image() const { return image_; }

 private:
  void buildTable(int depth, const DisplayLevels& levels);

  QImage image_;
  std::vector<std::uint32_t> table_;  // input value -> 0xffRRGGBB (mono) or grey byte (BGR)
  int table_depth_ = -1;
  DisplayLevels table_levels_{-1.0, -1.0};
};

}  // namespace docksight::ui
