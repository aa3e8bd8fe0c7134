#pragma once
// The sensor's fixed patterns: what makes one camera's frames differ from another's in the same
// way every frame. Per-pixel gain (photo-response non-uniformity, PRNU), per-pixel offset
// (dark-signal non-uniformity, DSNU) and hot pixels (a large dark current at fixed positions),
// all drawn once from the camera seed.
#include <cstdint>
#include <span>
#include <vector>

namespace docksight::core::simulator {

struct HotPixel final {
  int column = 0;
  float dark_current_e_per_s = 0.0f;
};

struct FixedPatternSpec final {
  int width_px = 0;
  int height_px = 0;
  double prnu_fraction = 0.0;               // RMS of the gain about 1
  double dsnu_e = 0.0;                      // RMS of the offset about 0, electrons
  double hot_pixel_fraction = 0.0;          // share of the pixels that are hot
  double hot_pixel_dark_current_e_per_s = 0.0;
  std::uint64_t camera_seed = 1;

  bool operator==(const FixedPatternSpec&) const = default;
};

class FixedPattern final {
 public:
  // Draws the patterns the spec asks for (none for zero values); the same spec gives the same
  // patterns.
  void build(const FixedPatternSpec& spec);
  const FixedPatternSpec& spec() const { return spec_; }
  bool empty() const { return gain_.empty() && offset_e_.empty() && hot_columns_.empty(); }

  // Row y's gains and offsets (width entries), or nullptr when that pattern is off.
  const float* gainRow(int y) const;
  const float* offsetRow_e(int y) const;
  // Row y's hot pixels, by increasing column.
  std::span<const HotPixel> hotPixelsOfRow(int y) const;
  std::size_t hotPixelCount() const { return hot_columns_.size(); }

 private:
  FixedPatternSpec spec_;
  std::vector<float> gain_;
  std::vector<float> offset_e_;
  std::vector<HotPixel> hot_columns_;        // row by row
  std::vector<std::size_t> hot_row_start_;   // height + 1 entries into hot_columns_
};

}  // namespace docksight::core::simulator
