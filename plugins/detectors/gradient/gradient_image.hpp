#pragma once
// The gradient image of the gradient detector (ALGORITHMS section 3, steps 1 and 2):
//   G = saturate8(|dx| * scale) + saturate8(|dy| * scale)   (saturating 8-bit add)
// with dx, dy the Sobel derivatives of the given kernel size and image borders reflected
// (BORDER_REFLECT_101), and its normalised box blur B (BORDER_REFLECT_101 too). This is exactly
// what cv::Sobel (16S for 8-bit input, 32F for 16-bit), cv::convertScaleAbs, cv::add and
// cv::blur produce; for 8- and 16-bit input, kernel 5 and an odd blur width one pass over the
// image computes B row by row, without any intermediate image.
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace docksight::plugins::gradient {

class GradientImage final {
 public:
  // Writes the pixels of `rect` (image coordinates) of G into `gradient`, which must be CV_8UC1
  // of the image's size; pixels outside `rect` are neighbours read from `image` as needed.
  // `image`: CV_8UC1 or CV_16UC1. `kernel_px`: 3, 5 or 7.
  void compute(const cv::Mat& image, const cv::Rect& rect, int kernel_px, double scale, cv::Mat& gradient);
  // Writes the pixels of `rect` of B, the blur_px x blur_px mean of G, into `blurred` (CV_8UC1
  // of the image's size). blur_px <= 1 writes G itself.
  void computeBlurred(const cv::Mat& image, const cv::Rect& rect, int kernel_px, double scale, int blur_px,
                      cv::Mat& blurred);
  // Always use the OpenCV operations (the reference the fused version must equal).
  void setFusedEnabled(bool enabled) { fused_enabled_ = enabled; }

 private:
  bool canFuse(const cv::Mat& image, int kernel_px, double scale, int blur_px) const;
  // G of image row y over columns [begin, end) (inside the image), written to out[0 .. end - begin);
  // `shift` as powerOfTwoShift(scale) gives it, once per image.
  void gradientRow(const cv::Mat& image, int y, int begin, int end, float scale, int shift, std::uint8_t* out);
  void computeWithOpenCv(const cv::Mat& image, const cv::Rect& rect, int kernel_px, double scale,
                         cv::Mat& gradient);
  void computeBlurredFused(const cv::Mat& image, const cv::Rect& rect, float scale, int blur_px,
                           cv::Mat& blurred);

  bool fused_enabled_ = true;
  // The vertical passes of one row span with its apron, [1 4 6 4 1] (smooth) and
  // [-1 -2 0 2 1] (deriv), for 8-bit and for 16-bit images.
  std::vector<std::int16_t> smooth16_, deriv16_;
  std::vector<std::int32_t> smooth32_, deriv32_;
  std::vector<std::uint8_t> ring_;     // the last blur_px rows of G over the blur's span
  std::vector<std::uint8_t> ring_zero_;  // per ring row: 1 where that row of G is known zero
  // Per image row, for one fused pass: whether it is zero over the columns the pass reads.
  static constexpr std::int8_t kUnknown = -1, kNonZero = 0, kZero = 1;
  std::vector<std::int8_t> image_row_zero_;
  std::vector<std::uint16_t> column_sums_;
  std::vector<std::uint16_t> box_sums_;
  cv::Mat dx_, dy_, abs_dx_, abs_dy_;
  cv::Mat unblurred_;  // G for the OpenCV path of computeBlurred
};

}  // namespace docksight::plugins::gradient
