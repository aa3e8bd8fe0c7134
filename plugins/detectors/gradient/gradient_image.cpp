#include "gradient_image.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "gradient_rows.hpp"

namespace docksight::plugins::gradient {

namespace {

constexpr int kSobelReach = 2;  // the 5x5 kernel reads two pixels either side
constexpr int kMaxFusedBlurPx = 15;

inline int reflected(int index, int size) { return cv::borderInterpolate(index, size, cv::BORDER_REFLECT_101); }

// n when scale is exactly 2^-n with 1 <= n <= kMaxShift, else 0.
int powerOfTwoShift(double scale) {
  int exponent = 0;
  const double mantissa = std::frexp(scale, &exponent);  // scale = mantissa * 2^exponent
  const int shift = 1 - exponent;
  return mantissa == 0.5 && shift >= 1 && shift <= rows::kMaxShift ? shift : 0;
}

// `row` holds image columns [span_begin, span_end); those inside [inside_begin, inside_end) are
// computed, the others (outside the image) become copies of the columns they reflect onto.
template <typename T>
void fillReflectedColumns(T* row, int span_begin, int span_end, int inside_begin, int inside_end, int width) {
  for (int c = span_begin; c < inside_begin; ++c) row[c - span_begin] = row[reflected(c, width) - span_begin];
  for (int c = inside_end; c < span_end; ++c) row[c - span_begin] = row[reflected(c, width) - span_begin];
}

// G of image row y over columns [begin, end) into out[0 .. end - begin). The vertical pass
// covers [begin - 2, end + 2); columns outside the image are reflected, which commutes with
// the vertical pass. `shift`: powerOfTwoShift(scale), for the integer horizontal pass.
template <typename Pixel, typename Sum>
void sobelRow(const cv::Mat& image, int y, int begin, int end, float scale, int shift,
              std::vector<Sum>& smooth_buffer, std::vector<Sum>& deriv_buffer, std::uint8_t* out) {
  const int width = image.cols;
  const int apron_begin = begin - kSobelReach;
  const int span = end - begin + 2 * kSobelReach;
  smooth_buffer.resize(static_cast<std::size_t>(span));
  deriv_buffer.resize(static_cast<std::size_t>(span));
  const int inside_begin = std::max(0, apron_begin);
  const int inside_end = std::min(width, end + kSobelReach);
  const Pixel* r[5];
  for (int k = 0; k < 5; ++k) {
    r[k] = image.ptr<Pixel>(reflected(y + k - kSobelReach, image.rows)) + inside_begin;
  }
  Sum* smooth = smooth_buffer.data();
  Sum* deriv = deriv_buffer.data();
  rows::sobel5Vertical(r, inside_end - inside_begin, smooth + (inside_begin - apron_begin),
                       deriv + (inside_begin - apron_begin));
  fillReflectedColumns(smooth, apron_begin, end + kSobelReach, inside_begin, inside_end, width);
  fillReflectedColumns(deriv, apron_begin, end + kSobelReach, inside_begin, inside_end, width);
  if constexpr (sizeof(Sum) == 2) {
    if (shift > 0) {
      rows::sobel5HorizontalShift(smooth + kSobelReach, deriv + kSobelReach, end - begin, shift, out);
      return;
    }
  }
  rows::sobel5Horizontal(smooth + kSobelReach, deriv + kSobelReach, end - begin, scale, out);
}

}  // namespace

bool GradientImage::canFuse(const cv::Mat& image, int kernel_px, double scale, int blur_px) const {
  // Reflection must stay inside the image: it needs more pixels than either reach.
  const int reach = std::max(kSobelReach, blur_px / 2);
  const bool depth_ok = image.depth() == CV_8U || image.depth() == CV_16U;
  // The 5x5 derivative of a step from 0 to the largest level is 48 times that level.
  const double largest_derivative = 48.0 * (image.depth() == CV_16U ? 65535.0 : 255.0);
  return fused_enabled_ && kernel_px == 5 && depth_ok && blur_px % 2 == 1 && blur_px <= kMaxFusedBlurPx &&
         image.cols > reach && image.rows > reach && image.cols >= 5 && image.rows >= 5 && scale >= 0.0 &&
         largest_derivative * scale < rows::kMaxScaledDerivative;
}

void GradientImage::compute(const cv::Mat& image, const cv::Rect& rect_in, int kernel_px, double scale,
                            cv::Mat& gradient) {
  const cv::Rect rect = rect_in & cv::Rect(0, 0, image.cols, image.rows);
  if (rect.empty()) return;
  if (!canFuse(image, kernel_px, scale, 1)) {
    computeWithOpenCv(image, rect, kernel_px, scale, gradient);
    return;
  }
  const int shift = powerOfTwoShift(scale);
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    gradientRow(image, y, rect.x, rect.x + rect.width, static_cast<float>(scale), shift,
                gradient.ptr<std::uint8_t>(y) + rect.x);
  }
}

void GradientImage::computeBlurred(const cv::Mat& image, const cv::Rect& rect_in, int kernel_px, double scale,
                                   int blur_px, cv::Mat& blurred) {
  const cv::Rect whole(0, 0, image.cols, image.rows);
  const cv::Rect rect = rect_in & whole;
  if (rect.empty()) return;
  if (blur_px <= 1) {
    compute(image, rect, kernel_px, scale, blurred);
    return;
  }
  if (canFuse(image, kernel_px, scale, blur_px)) {
    computeBlurredFused(image, rect, static_cast<float>(scale), blur_px, blurred);
    return;
  }
  // cv::blur of an ROI header reads its neighbours from the parent: compute G there too.
  const int reach = blur_px / 2 + 1;
  const cv::Rect grown =
      cv::Rect(rect.x - reach, rect.y - reach, rect.width + 2 * reach, rect.height + 2 * reach) & whole;
  unblurred_.create(image.size(), CV_8UC1);
  compute(image, grown, kernel_px, scale, unblurred_);
  cv::Mat target = blurred(rect);
  cv::blur(unblurred_(rect), target, cv::Size(blur_px, blur_px));
}

void GradientImage::computeWithOpenCv(const cv::Mat& image, const cv::Rect& rect, int kernel_px,
                                      double scale, cv::Mat& gradient) {
  // ROI headers: cv::Sobel reads the neighbours outside `rect` from the parent image.
  const int depth = image.depth() == CV_8U ? CV_16S : CV_32F;
  cv::Sobel(image(rect), dx_, depth, 1, 0, kernel_px);
  cv::Sobel(image(rect), dy_, depth, 0, 1, kernel_px);
  cv::convertScaleAbs(dx_, abs_dx_, scale);
  cv::convertScaleAbs(dy_, abs_dy_, scale);
  cv::Mat target = gradient(rect);
  cv::add(abs_dx_, abs_dy_, target);
}

void GradientImage::gradientRow(const cv::Mat& image, int y, int begin, int end, float scale, int shift,
                                std::uint8_t* out) {
  if (image.depth() == CV_16U) {
    sobelRow<std::uint16_t>(image, y, begin, end, scale, 0, smooth32_, deriv32_, out);
  } else {
    sobelRow<std::uint8_t>(image, y, begin, end, scale, shift, smooth16_, deriv16_, out);
  }
}

void GradientImage::computeBlurredFused(const cv::Mat& image, const cv::Rect& rect, float scale, int blur_px,
                                        cv::Mat& blurred) {
  const int width = image.cols;
  const int height = image.rows;
  const int radius = blur_px / 2;
  // The blur reads G over [span_begin, span_begin + span); columns outside the image are
  // reflected copies of columns inside it.
  const int span_begin = rect.x - radius;
  const int span = rect.width + 2 * radius;
  const int inside_begin = std::max(0, span_begin);
  const int inside_end = std::min(width, rect.x + rect.width + radius);
  ring_.resize(static_cast<std::size_t>(blur_px) * span);
  column_sums_.resize(static_cast<std::size_t>(span));
  box_sums_.resize(static_cast<std::size_t>(rect.width));
  const auto ring_row = [&](int g) { return ring_.data() + static_cast<std::size_t>(g % blur_px) * span; };

  // Rows of G enter the ring in increasing order; every blurred row reads the blur_px rows
  // around it (reflected at the image's top and bottom), which are always the last computed.
  int next_row = std::max(0, rect.y - radius);
  const float inverse_area = 1.0f / static_cast<float>(blur_px * blur_px);
  const int shift = powerOfTwoShift(scale);
  const std::uint8_t* window[kMaxFusedBlurPx];
  // A row of G whose five image rows are zero over the columns it reads is zero, and a blurred
  // row whose blur_px rows of G are zero is zero: both are written, not computed. Exact, and
  // most of a colour-contrast frame (water, walls) is such rows.
  const int read_begin = std::max(0, inside_begin - kSobelReach);
  const int read_end = std::min(width, inside_end + kSobelReach);
  image_row_zero_.assign(static_cast<std::size_t>(height), kUnknown);
  const auto image_row_zero = [&](int r) {
    std::int8_t& known = image_row_zero_[static_cast<std::size_t>(r)];
    if (known == kUnknown) {
      const bool zero = image.depth() == CV_16U
                            ? rows::allZero(image.ptr<std::uint16_t>(r) + read_begin, read_end - read_begin)
                            : rows::allZero(image.ptr<std::uint8_t>(r) + read_begin, read_end - read_begin);
      known = zero ? kZero : kNonZero;
    }
    return known == kZero;
  };
  ring_zero_.assign(static_cast<std::size_t>(blur_px), 0);
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    const int last_needed = std::min(height - 1, y + radius);
    for (; next_row <= last_needed; ++next_row) {
      std::uint8_t* row = ring_row(next_row);
      bool zero = true;
      for (int k = -kSobelReach; k <= kSobelReach && zero; ++k) zero = image_row_zero(reflected(next_row + k, height));
      ring_zero_[static_cast<std::size_t>(next_row % blur_px)] = zero ? 1 : 0;
      if (zero) {
        std::fill(row, row + span, std::uint8_t{0});
        continue;
      }
      gradientRow(image, next_row, inside_begin, inside_end, scale, shift, row + (inside_begin - span_begin));
      fillReflectedColumns(row, span_begin, span_begin + span, inside_begin, inside_end, width);
    }
    bool zero = true;
    for (int k = 0; k < blur_px; ++k) {
      const int g = reflected(y + k - radius, height);
      window[k] = ring_row(g);
      zero = zero && ring_zero_[static_cast<std::size_t>(g % blur_px)] != 0;
    }
    std::uint8_t* out = blurred.ptr<std::uint8_t>(y) + rect.x;
    if (zero) {
      std::fill(out, out + rect.width, std::uint8_t{0});
      continue;
    }
    rows::sumColumns(window, blur_px, span, column_sums_.data());
    rows::boxMean(column_sums_.data() + radius, rect.width, radius, inverse_area, box_sums_.data(), out);
  }
}

}  // namespace docksight::plugins::gradient
