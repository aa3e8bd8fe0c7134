#include "docksight/frame.hpp"

#include <opencv2/core.hpp>

namespace docksight::core {

std::string frameProblem(const Frame& frame) {
  const cv::Mat& image = frame.image;
  if (image.empty()) return "the frame is empty";
  if (image.dims != 2) return "the frame is not a 2-D image";
  const int type = image.type();
  if (type != CV_8UC1 && type != CV_16UC1 && type != CV_8UC3 && type != CV_16UC3)
    return "unsupported pixel type (expected 8-bit or 16-bit mono or BGR)";
  if (image.cols < 2 || image.rows < 2)
    return "the frame is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
           " pixels, too small to hold an LED";
  if (frame.significant_bits < 1 || frame.significant_bits > 16 ||
      (image.depth() == CV_8U && frame.significant_bits > 8))
    return "significant bits " + std::to_string(frame.significant_bits) + " do not fit the pixel type";
  return {};
}

}  // namespace docksight::core
