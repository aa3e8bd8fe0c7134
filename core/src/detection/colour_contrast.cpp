#include "docksight/detection/colour_contrast.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>

namespace docksight::core {

namespace {

// A clipped pixel reads full scale; two levels of slack (8-bit) cover cameras whose white
// point sits just below it.
int clipLevel(double full_scale) { return static_cast<int>(std::floor(full_scale * (1.0 - 2.0 / 255.0))); }

template <typename Pixel>
struct Lanes;
template <>
struct Lanes<std::uint8_t> {
  using Vector = cv::v_uint8x16;
  static Vector all(int v) { return cv::v_setall_u8(static_cast<std::uint8_t>(v)); }
};
template <>
struct Lanes<std::uint16_t> {
  using Vector = cv::v_uint16x8;
  static Vector all(int v) { return cv::v_setall_u16(static_cast<std::uint16_t>(v)); }
};

}  // namespace

template <typename Pixel>
void ColourContrast::contrastPass(const cv::Mat& bgr, int colour_index, int clip_level, cv::Mat& out) {
  using V = typename Lanes<Pixel>::Vector;
  constexpr int kLanes = V::nlanes;
  const int width = bgr.cols;
  const V clip = Lanes<Pixel>::all(clip_level - 1);
  for (int y = 0; y < bgr.rows; ++y) {
    const Pixel* src = bgr.ptr<Pixel>(y);
    Pixel* dst = out.ptr<Pixel>(y);
    int x = 0;
    for (; x + kLanes <= width; x += kLanes) {
      V b, g, r;
      cv::v_load_deinterleave(src + 3 * x, b, g, r);
      const V led = colour_index == 0 ? b : colour_index == 1 ? g : r;
      const V others = colour_index == 0 ? cv::v_max(g, r) : colour_index == 1 ? cv::v_max(b, r) : cv::v_max(b, g);
      cv::v_store(dst + x, led - others);  // saturating: negative contrast is 0
      if (cv::v_check_any(led > clip)) {
        for (int k = x; k < x + kLanes; ++k) {
          if (src[3 * k + colour_index] >= clip_level) clipped_.push_back(y * width + k);
        }
      }
    }
    for (; x < width; ++x) {
      const int led = src[3 * x + colour_index];
      const int others = std::max(src[3 * x + (colour_index + 1) % 3], src[3 * x + (colour_index + 2) % 3]);
      dst[x] = static_cast<Pixel>(std::max(0, led - others));
      if (led >= clip_level) clipped_.push_back(y * width + x);
    }
  }
}

template <typename Pixel>
void ColourContrast::fillClippedRegions(cv::Mat& out, int full_scale, double min_ring_contrast) {
  const int width = out.cols, height = out.rows;
  const std::size_t pixel_count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (state_.size() != pixel_count) state_.assign(pixel_count, 0);
  for (int index : clipped_) state_[static_cast<std::size_t>(index)] = 1;
  const auto at = [&](int index) -> Pixel& {
    return out.ptr<Pixel>(index / width)[index % width];
  };
  for (int seed : clipped_) {
    if (state_[static_cast<std::size_t>(seed)] != 1) continue;
    component_.clear();
    stack_.assign(1, seed);
    state_[static_cast<std::size_t>(seed)] = 2;
    double ring_sum = 0.0;
    int ring_count = 0;
    while (!stack_.empty()) {
      const int index = stack_.back();
      stack_.pop_back();
      component_.push_back(index);
      const int x = index % width, y = index / width;
      for (int dy = -1; dy <= 1; ++dy) {
        const int ny = y + dy;
        if (ny < 0 || ny >= height) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx;
          if ((dx == 0 && dy == 0) || nx < 0 || nx >= width) continue;
          const int neighbour = ny * width + nx;
          std::uint8_t& s = state_[static_cast<std::size_t>(neighbour)];
          if (s == 1) {
            s = 2;
            stack_.push_back(neighbour);
          } else if (s == 0) {
            ring_sum += static_cast<double>(at(neighbour));
            ++ring_count;
          }
        }
      }
    }
    ClippedRegion region;
    region.area_px = static_cast<int>(component_.size());
    region.ring_contrast = ring_count > 0 ? ring_sum / ring_count : 0.0;
    // A region with no ring fills the whole frame: nothing says it is an LED.
    region.led_core = ring_count > 0 && region.ring_contrast >= min_ring_contrast;
    const Pixel fill = region.led_core ? static_cast<Pixel>(full_scale)
                                       : static_cast<Pixel>(std::lround(region.ring_contrast));
    for (int index : component_) at(index) = fill;
    regions_.push_back(region);
  }
  for (int index : clipped_) state_[static_cast<std::size_t>(index)] = 0;
}

void ColourContrast::compute(const cv::Mat& bgr, int colour_index, double full_scale,
                             double min_ring_contrast_fraction, cv::Mat& out) {
  const bool sixteen = bgr.depth() == CV_16U;
  out.create(bgr.size(), sixteen ? CV_16UC1 : CV_8UC1);
  clipped_.clear();
  regions_.clear();
  const int clip_level = clipLevel(full_scale);
  const int scale = static_cast<int>(full_scale);
  const double min_ring = min_ring_contrast_fraction * full_scale;
  if (sixteen) {
    contrastPass<std::uint16_t>(bgr, colour_index, clip_level, out);
    if (!clipped_.empty()) fillClippedRegions<std::uint16_t>(out, scale, min_ring);
  } else {
    contrastPass<std::uint8_t>(bgr, colour_index, clip_level, out);
    if (!clipped_.empty()) fillClippedRegions<std::uint8_t>(out, scale, min_ring);
  }
}

}  // namespace docksight::core
