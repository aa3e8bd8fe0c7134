#include "fixed_pattern.hpp"

#include <algorithm>
#include <cmath>

#include "random.hpp"

namespace docksight::core::simulator {

namespace {

// Stream purposes of the camera seed, so that turning one pattern on never changes another.
constexpr std::uint64_t kGainStream = 11;
constexpr std::uint64_t kOffsetStream = 12;
constexpr std::uint64_t kHotPixelStream = 13;

}  // namespace

void FixedPattern::build(const FixedPatternSpec& spec) {
  spec_ = spec;
  gain_.clear();
  offset_e_.clear();
  hot_columns_.clear();
  hot_row_start_.clear();
  const std::size_t width = static_cast<std::size_t>(std::max(spec.width_px, 0));
  const std::size_t height = static_cast<std::size_t>(std::max(spec.height_px, 0));
  const std::size_t pixels = width * height;
  if (pixels == 0) return;

  if (spec.prnu_fraction > 0.0) {
    NormalStream normal(streamSeed(spec.camera_seed, 0, kGainStream));
    gain_.resize(pixels);
    const auto rms = static_cast<float>(spec.prnu_fraction);
    // A pixel cannot give negative charge; at the largest allowed PRNU (0.5) this clips
    // beyond 2 sigma only.
    for (float& gain : gain_) gain = std::max(0.0f, 1.0f + rms * normal.next());
  }
  if (spec.dsnu_e > 0.0) {
    NormalStream normal(streamSeed(spec.camera_seed, 0, kOffsetStream));
    offset_e_.resize(pixels);
    const auto rms = static_cast<float>(spec.dsnu_e);
    for (float& offset : offset_e_) offset = rms * normal.next();
  }
  if (spec.hot_pixel_fraction > 0.0 && spec.hot_pixel_dark_current_e_per_s > 0.0) {
    const auto count = std::min(pixels, static_cast<std::size_t>(std::llround(spec.hot_pixel_fraction * static_cast<double>(pixels))));
    Xoshiro256 random(streamSeed(spec.camera_seed, 0, kHotPixelStream));
    // Distinct positions: draw until `count` different pixels are hot (the fraction is at
    // most a few percent, so few draws repeat).
    std::vector<std::uint8_t> hot(pixels, 0);
    std::vector<float> rate(pixels, 0.0f);
    std::size_t chosen = 0;
    while (chosen < count) {
      const auto index = static_cast<std::size_t>(random.uniform() * static_cast<double>(pixels));
      if (index >= pixels || hot[index] != 0) continue;
      hot[index] = 1;
      rate[index] = static_cast<float>(spec.hot_pixel_dark_current_e_per_s * (0.5 + random.uniform()));
      ++chosen;
    }
    hot_row_start_.assign(height + 1, 0);
    hot_columns_.reserve(count);
    for (std::size_t y = 0; y < height; ++y) {
      hot_row_start_[y] = hot_columns_.size();
      for (std::size_t x = 0; x < width; ++x) {
        const std::size_t index = y * width + x;
        if (hot[index] != 0) hot_columns_.push_back(HotPixel{static_cast<int>(x), rate[index]});
      }
    }
    hot_row_start_[height] = hot_columns_.size();
  }
}

const float* FixedPattern::gainRow(int y) const {
  if (gain_.empty()) return nullptr;
  return gain_.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(spec_.width_px);
}

const float* FixedPattern::offsetRow_e(int y) const {
  if (offset_e_.empty()) return nullptr;
  return offset_e_.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(spec_.width_px);
}

std::span<const HotPixel> FixedPattern::hotPixelsOfRow(int y) const {
  if (hot_row_start_.empty()) return {};
  const std::size_t row = static_cast<std::size_t>(y);
  return std::span<const HotPixel>(hot_columns_.data() + hot_row_start_[row], hot_row_start_[row + 1] - hot_row_start_[row]);
}

}  // namespace docksight::core::simulator
