#include "docksight/detection/blob_finder.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#include "foreground_scan.hpp"
#include "pixel_lanes.hpp"

namespace docksight::core {

namespace {

// Tiles are 16 x 16 px: one SIMD register of 8-bit pixels wide, and far smaller than any
// sparse-LED frame's dark gaps.
constexpr int kTile = kBlobTilePx;

using detail::nextForeground;
using detail::PixelLanes;

// True when some column of the block [x0, x0 + n) is above the threshold in every given row
// (null rows lie outside the region and count as above, as the erosion's border does).
template <typename Pixel>
bool columnAbove(const Pixel* const* rows, int run, int x0, int n, int threshold) {
  using Lanes = PixelLanes<Pixel>;
  const typename Lanes::Vector t = Lanes::all(static_cast<Pixel>(threshold));
  int x = x0;
  for (; x + Lanes::kCount <= x0 + n; x += Lanes::kCount) {
    typename Lanes::Vector all = Lanes::all(std::numeric_limits<Pixel>::max());
    for (int k = 0; k < run; ++k) {
      if (rows[k] != nullptr) all = all & (cv::v_load(rows[k] + x) > t);
    }
    if (cv::v_check_any(all)) return true;
  }
  for (; x < x0 + n; ++x) {
    bool above = true;
    for (int k = 0; k < run && above; ++k) above = rows[k] == nullptr || rows[k][x] > threshold;
    if (above) return true;
  }
  return false;
}

// One bit per tile column, `words` 64-bit words per tile row.
inline bool testBit(const std::uint64_t* bits, int column) {
  return ((bits[column >> 6] >> (column & 63)) & 1u) != 0;
}
inline void setBit(std::uint64_t* bits, int column) { bits[column >> 6] |= std::uint64_t{1} << (column & 63); }

// How a tile is found hot: it holds a pixel above the threshold, or (stronger, for runs of two
// or more rows) a column holds two vertically adjacent pixels above it, the upper one in the
// tile or in the row just above it.
enum class HotTest {
  AnyPixel = 1,
  AdjacentPair,
};

// The peak over a block's rows (AnyPixel) or over its adjacent pairs' smaller pixels
// (AdjacentPair), of one register from column x.
template <typename Pixel, HotTest kTest>
typename PixelLanes<Pixel>::Vector hotPeak(const Pixel* const* rows, int height, int x) {
  using Vector = typename PixelLanes<Pixel>::Vector;
  Vector peak = cv::v_load(rows[0] + x);
  if constexpr (kTest == HotTest::AnyPixel) {
    for (int k = 1; k < height; ++k) peak = cv::v_max(peak, cv::v_load(rows[k] + x));
  } else {
    Vector above = peak;
    peak = PixelLanes<Pixel>::all(0);
    for (int k = 1; k < height; ++k) {
      const Vector below = cv::v_load(rows[k] + x);
      peak = cv::v_max(peak, cv::v_min(above, below));
      above = below;
    }
  }
  return peak;
}

// The same for four registers side by side: independent chains keep the vector units busy.
template <typename Vector>
struct HotPeaks {
  Vector a, b, c, d;
};
template <typename Pixel, HotTest kTest>
HotPeaks<typename PixelLanes<Pixel>::Vector> hotPeaks(const Pixel* const* rows, int height, int x) {
  using Lanes = PixelLanes<Pixel>;
  using Vector = typename Lanes::Vector;
  constexpr int n = Lanes::kCount;
  Vector a = cv::v_load(rows[0] + x), b = cv::v_load(rows[0] + x + n);
  Vector c = cv::v_load(rows[0] + x + 2 * n), d = cv::v_load(rows[0] + x + 3 * n);
  if constexpr (kTest == HotTest::AnyPixel) {
    for (int k = 1; k < height; ++k) {
      const Pixel* row = rows[k] + x;
      a = cv::v_max(a, cv::v_load(row));
      b = cv::v_max(b, cv::v_load(row + n));
      c = cv::v_max(c, cv::v_load(row + 2 * n));
      d = cv::v_max(d, cv::v_load(row + 3 * n));
    }
    return {a, b, c, d};
  } else {
    const Vector zero = Lanes::all(0);
    Vector pa = zero, pb = zero, pc = zero, pd = zero;
    for (int k = 1; k < height; ++k) {
      const Pixel* row = rows[k] + x;
      const Vector na = cv::v_load(row), nb = cv::v_load(row + n);
      const Vector nc = cv::v_load(row + 2 * n), nd = cv::v_load(row + 3 * n);
      pa = cv::v_max(pa, cv::v_min(a, na));
      pb = cv::v_max(pb, cv::v_min(b, nb));
      pc = cv::v_max(pc, cv::v_min(c, nc));
      pd = cv::v_max(pd, cv::v_min(d, nd));
      a = na, b = nb, c = nc, d = nd;
    }
    return {pa, pb, pc, pd};
  }
}

// Sets the bit of every hot tile. Per row of a tile's block one vector load and max (and for
// pairs one min with the row above), and one compare per register: far cheaper than the run test,
// which then runs only where this cannot rule a tile out. Noise above a percentile threshold
// seldom holds adjacent pairs, so the pair test leaves few hot tiles even when many tiles hold
// a pixel above.
template <typename Pixel, HotTest kTest>
void findHotTiles(const cv::Mat& level, int threshold, const cv::Rect& region, int tile_rows, int words,
                  std::uint64_t* hot) {
  using Lanes = PixelLanes<Pixel>;
  using Vector = typename Lanes::Vector;
  const Vector t = Lanes::all(static_cast<Pixel>(threshold));
  const int y_end = region.y + region.height;
  const Pixel* rows[kTile + 2];  // pairs: the row above the tile, its rows, the row below
  for (int ty = 0; ty < tile_rows; ++ty) {
    const int y0 = region.y + ty * kTile;
    const int y1 = std::min(y0 + kTile, y_end);
    // AnyPixel: the tile's rows. AdjacentPair: pairs (y, y + 1) in the region with y from
    // y0 - 1 to y1 - 1, i.e. the rows from max(y0 - 1, region.y) to min(y1, y_end - 1).
    const int first = kTest == HotTest::AnyPixel ? y0 : std::max(y0 - 1, region.y);
    const int last = kTest == HotTest::AnyPixel ? y1 - 1 : std::min(y1, y_end - 1);
    const int height = last - first + 1;
    if (kTest == HotTest::AdjacentPair && height < 2) continue;  // a one-row region has no pairs
    for (int k = 0; k < height; ++k) rows[k] = level.ptr<Pixel>(first + k);
    std::uint64_t* bits = hot + static_cast<std::size_t>(ty) * words;
    // Columns relative to region.x; whole registers first, four at a time.
    constexpr int kGroup = 4;
    const int vector_end = region.width / Lanes::kCount * Lanes::kCount;
    int x = 0;
    for (; x + kGroup * Lanes::kCount <= vector_end; x += kGroup * Lanes::kCount) {
      const HotPeaks<Vector> peak = hotPeaks<Pixel, kTest>(rows, height, region.x + x);
      if (cv::v_check_any(peak.a > t)) setBit(bits, x / kTile);
      if (cv::v_check_any(peak.b > t)) setBit(bits, (x + Lanes::kCount) / kTile);
      if (cv::v_check_any(peak.c > t)) setBit(bits, (x + 2 * Lanes::kCount) / kTile);
      if (cv::v_check_any(peak.d > t)) setBit(bits, (x + 3 * Lanes::kCount) / kTile);
    }
    for (; x < vector_end; x += Lanes::kCount) {
      if (cv::v_check_any(hotPeak<Pixel, kTest>(rows, height, region.x + x) > t)) setBit(bits, x / kTile);
    }
    for (; x < region.width; ++x) {
      const int column = region.x + x;
      bool any = false;
      if constexpr (kTest == HotTest::AnyPixel) {
        for (int k = 0; k < height && !any; ++k) any = rows[k][column] > threshold;
      } else {
        for (int k = 1; k < height && !any; ++k) {
          any = rows[k - 1][column] > threshold && rows[k][column] > threshold;
        }
      }
      if (any) setBit(bits, x / kTile);
    }
  }
}

// Marks the tiles that can hold a pixel surviving erosion by a `run`-wide square: such a pixel
// lies in a vertical run of `run` pixels above the threshold. Isolated noise pixels above a
// percentile threshold mark nothing, so windows stay few and small.
//
// The definition: for each start row, the run's rows (rows outside the region count as above)
// are tested in every tile column; where some column passes, the tiles the run's in-region
// rows fall in are marked. The marks here are exactly those, found faster:
// - run 1: a tile is marked when it holds a pixel above, which is the AnyPixel test itself;
// - a run with two or more rows in the region passes only in a column where every tile it
//   falls in holds an adjacent pair above (the pair inside the tile, or crossing its top or
//   bottom edge when the tile holds one of the run's rows): the run test runs only in tile
//   columns where all those tiles are hot, and not all marked already;
// - a run with one row in the region (the first and the last start row; every start row of a
//   one-row region) is tested in
//   every tile column not yet marked.
template <typename Pixel>
void markTiles(const cv::Mat& level, int threshold, const cv::Rect& region, int run, int tile_columns,
               int tile_rows, std::vector<std::uint64_t>& hot, std::vector<std::uint64_t>& marked,
               std::vector<unsigned char>& tiles) {
  if (threshold >= std::numeric_limits<Pixel>::max()) return;  // no pixel can be above
  if (threshold < 0) {
    // Every pixel is above: every tile can hold a survivor.
    std::fill(tiles.begin(), tiles.end(), 1);
    return;
  }
  constexpr int kMaxRun = 32;  // a shorter run is a weaker test, still never misses a pixel
  run = std::clamp(run, 1, kMaxRun);
  const int words = (tile_columns + 63) / 64;
  hot.assign(static_cast<std::size_t>(words) * tile_rows, 0);
  marked.assign(hot.size(), 0);
  if (run == 1) {
    findHotTiles<Pixel, HotTest::AnyPixel>(level, threshold, region, tile_rows, words, marked.data());
  } else {
    findHotTiles<Pixel, HotTest::AdjacentPair>(level, threshold, region, tile_rows, words, hot.data());
  }

  const Pixel* rows[kMaxRun];
  const int y_end = region.y + region.height;
  const std::uint64_t last_word_columns =
      tile_columns % 64 == 0 ? ~std::uint64_t{0} : (std::uint64_t{1} << (tile_columns % 64)) - 1;
  for (int start = run == 1 ? y_end : region.y - (run - 1); start < y_end; ++start) {
    const int first_row = std::max(start, region.y);
    const int last_row = std::min(start + run - 1, y_end - 1);
    const int first_tile_row = (first_row - region.y) / kTile;
    const int last_tile_row = (last_row - region.y) / kTile;
    const bool one_row = first_row == last_row;
    bool rows_ready = false;
    for (int w = 0; w < words; ++w) {
      std::uint64_t candidates = w + 1 == words ? last_word_columns : ~std::uint64_t{0};
      std::uint64_t done = ~std::uint64_t{0};
      for (int ty = first_tile_row; ty <= last_tile_row; ++ty) {
        if (!one_row) candidates &= hot[static_cast<std::size_t>(ty) * words + w];
        done &= marked[static_cast<std::size_t>(ty) * words + w];
      }
      candidates &= ~done;
      if (candidates == 0) continue;
      if (!rows_ready) {
        for (int k = 0; k < run; ++k) {
          const int y = start + k;
          rows[k] = (y >= region.y && y < y_end) ? level.ptr<Pixel>(y) : nullptr;
        }
        rows_ready = true;
      }
      while (candidates != 0) {
        const int tx = w * 64 + std::countr_zero(candidates);
        candidates &= candidates - 1;
        const int x0 = region.x + tx * kTile;
        const int n = std::min(kTile, region.x + region.width - x0);
        if (columnAbove<Pixel>(rows, run, x0, n, threshold)) {
          for (int ty = first_tile_row; ty <= last_tile_row; ++ty) {
            setBit(marked.data() + static_cast<std::size_t>(ty) * words, tx);
          }
        }
      }
    }
  }
  for (int ty = 0; ty < tile_rows; ++ty) {
    const std::uint64_t* bits = marked.data() + static_cast<std::size_t>(ty) * words;
    unsigned char* row = tiles.data() + static_cast<std::size_t>(ty) * tile_columns;
    for (int tx = 0; tx < tile_columns; ++tx) row[tx] = testBit(bits, tx) ? 1 : 0;
  }
}

template <typename Pixel>
void binarise(const cv::Mat& level, int threshold, const cv::Mat& ignore_mask, const cv::Rect& window,
              cv::Mat& binary) {
  binary.create(window.size(), CV_8UC1);
  if (threshold < 0 || threshold >= std::numeric_limits<Pixel>::max()) {
    binary.setTo(threshold < 0 ? 255 : 0);  // every pixel above, or none
  } else {
    using Lanes = PixelLanes<Pixel>;
    const typename Lanes::Vector t = Lanes::all(static_cast<Pixel>(threshold));
    for (int y = 0; y < window.height; ++y) {
      const Pixel* src = level.ptr<Pixel>(window.y + y) + window.x;
      std::uint8_t* dst = binary.ptr<std::uint8_t>(y);
      int x = 0;
      for (; x + 16 <= window.width; x += 16) cv::v_store(dst + x, Lanes::above16(src + x, t));
      for (; x < window.width; ++x) dst[x] = src[x] > threshold ? 255 : 0;
    }
  }
  if (ignore_mask.empty()) return;
  const cv::v_uint8x16 zero = cv::v_setzero_u8();
  for (int y = 0; y < window.height; ++y) {
    const std::uint8_t* ignore = ignore_mask.ptr<std::uint8_t>(window.y + y) + window.x;
    std::uint8_t* dst = binary.ptr<std::uint8_t>(y);
    int x = 0;
    for (; x + 16 <= window.width; x += 16) {
      cv::v_store(dst + x, cv::v_load(dst + x) & (cv::v_load(ignore + x) == zero));
    }
    for (; x < window.width; ++x) {
      if (ignore[x] != 0) dst[x] = 0;
    }
  }
}

inline double rowValue(const std::uint8_t* row, bool sixteen_bit, int x) {
  return sixteen_bit ? static_cast<double>(reinterpret_cast<const std::uint16_t*>(row)[x])
                     : static_cast<double>(row[x]);
}

}  // namespace

cv::Mat erosionCandidateTiles(const cv::Mat& level, int threshold, const cv::Rect& region_in, int erode_px) {
  const cv::Rect region = region_in & cv::Rect(0, 0, level.cols, level.rows);
  if (region.empty() || level.channels() != 1 || (level.depth() != CV_8U && level.depth() != CV_16U)) {
    return {};
  }
  const int tile_columns = (region.width + kTile - 1) / kTile;
  const int tile_rows = (region.height + kTile - 1) / kTile;
  std::vector<unsigned char> tiles(static_cast<std::size_t>(tile_columns) * tile_rows, 0);
  std::vector<std::uint64_t> hot, marked;
  const int run = std::max(1, erode_px);
  if (level.depth() == CV_16U) {
    markTiles<std::uint16_t>(level, threshold, region, run, tile_columns, tile_rows, hot, marked, tiles);
  } else {
    markTiles<std::uint8_t>(level, threshold, region, run, tile_columns, tile_rows, hot, marked, tiles);
  }
  return cv::Mat(tile_rows, tile_columns, CV_8UC1, tiles.data()).clone();
}

void BlobFinder::findActiveTiles(const cv::Mat& level, int threshold, const cv::Rect& region, int run) {
  tile_columns_ = (region.width + kTile - 1) / kTile;
  tile_rows_ = (region.height + kTile - 1) / kTile;
  tiles_.assign(static_cast<std::size_t>(tile_columns_) * tile_rows_, 0);
  if (level.depth() == CV_16U) {
    markTiles<std::uint16_t>(level, threshold, region, run, tile_columns_, tile_rows_, hot_bits_, marked_bits_,
                             tiles_);
  } else {
    markTiles<std::uint8_t>(level, threshold, region, run, tile_columns_, tile_rows_, hot_bits_, marked_bits_,
                            tiles_);
  }
}

void BlobFinder::collectWindows(const cv::Rect& region, int margin) {
  std::vector<int>& stack = stack_;
  for (int ty = 0; ty < tile_rows_; ++ty) {
    for (int tx = 0; tx < tile_columns_; ++tx) {
      if (tiles_[static_cast<std::size_t>(ty) * tile_columns_ + tx] != 1) continue;
      int x_min = tx, x_max = tx, y_min = ty, y_max = ty;
      stack.assign(1, ty * tile_columns_ + tx);
      tiles_[static_cast<std::size_t>(ty) * tile_columns_ + tx] = 2;
      while (!stack.empty()) {
        const int index = stack.back();
        stack.pop_back();
        const int cy = index / tile_columns_;
        const int cx = index % tile_columns_;
        x_min = std::min(x_min, cx); x_max = std::max(x_max, cx);
        y_min = std::min(y_min, cy); y_max = std::max(y_max, cy);
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int ny = cy + dy, nx = cx + dx;
            if (ny < 0 || nx < 0 || ny >= tile_rows_ || nx >= tile_columns_) continue;
            unsigned char& tile = tiles_[static_cast<std::size_t>(ny) * tile_columns_ + nx];
            if (tile == 1) {
              tile = 2;
              stack.push_back(ny * tile_columns_ + nx);
            }
          }
        }
      }
      const cv::Rect window(region.x + x_min * kTile - margin, region.y + y_min * kTile - margin,
                            (x_max - x_min + 1) * kTile + 2 * margin, (y_max - y_min + 1) * kTile + 2 * margin);
      windows_.push_back(window & region);
    }
  }
  // Windows that overlap are merged (their union's bounding rectangle) until none overlap, so
  // that no blob is split or found twice. Rows sorted by top edge keep each pass near-linear.
  bool merged = true;
  while (merged) {
    merged = false;
    std::sort(windows_.begin(), windows_.end(), [](const cv::Rect& a, const cv::Rect& b) { return a.y < b.y; });
    for (std::size_t i = 0; i < windows_.size(); ++i) {
      if (windows_[i].empty()) continue;
      for (std::size_t j = i + 1; j < windows_.size(); ++j) {
        if (windows_[j].y >= windows_[i].y + windows_[i].height) break;  // sorted: no more overlaps
        if (windows_[j].empty()) continue;
        if (!(windows_[i] & windows_[j]).empty()) {
          windows_[i] |= windows_[j];
          windows_[j] = cv::Rect();
          merged = true;
        }
      }
    }
    std::erase_if(windows_, [](const cv::Rect& r) { return r.empty(); });
  }
}

void BlobFinder::find(const cv::Mat& level, int threshold, const cv::Mat& intensity,
                      const cv::Mat& ignore_mask, const cv::Rect& region_in,
                      const BlobFinderSettings& settings, std::vector<BlobMeasurement>& out) {
  const cv::Rect region = region_in & cv::Rect(0, 0, level.cols, level.rows);
  if (region.empty() || level.channels() != 1 ||
      (level.depth() != CV_8U && level.depth() != CV_16U) || intensity.size() != level.size()) {
    return;
  }
  findActiveTiles(level, threshold, region, std::max(1, settings.erode_px));

  // Each group of touching active tiles becomes one window, grown by a margin wide enough
  // that erode + dilate inside it equals the operation on the whole region: every pixel that
  // can survive the erosion is at least `margin` from a window edge that is not a region edge.
  const int margin = std::max(1, settings.erode_px) + std::max(1, settings.dilate_px) + 2;
  windows_.clear();
  std::size_t active = 0;
  for (unsigned char tile : tiles_) active += tile;
  if (active == 0) return;
  if (2 * active > tiles_.size()) {
    // Dense foreground (noise above the threshold everywhere): one window is cheapest.
    windows_.push_back(region);
  } else {
    collectWindows(region, margin);
  }
  for (const cv::Rect& window : windows_) {
    processWindow(level, threshold, intensity, ignore_mask, region, window, settings, out);
  }
}

void BlobFinder::processWindow(const cv::Mat& level, int threshold, const cv::Mat& intensity,
                               const cv::Mat& ignore_mask, const cv::Rect& region, const cv::Rect& inner,
                               const BlobFinderSettings& settings, std::vector<BlobMeasurement>& out) {
  // Pixels above the threshold may lie anywhere near the window (only erosion survivors are
  // kept far from its edges): binarise an apron around it too, so that erosion inside the
  // window sees the real neighbours, then clear the apron so that dilation cannot grow
  // anything in from outside.
  const int apron = settings.erode_px > 1 ? settings.erode_px : 0;
  const cv::Rect window = cv::Rect(inner.x - apron, inner.y - apron, inner.width + 2 * apron,
                                   inner.height + 2 * apron) & region;
  if (level.depth() == CV_16U) {
    binarise<std::uint16_t>(level, threshold, ignore_mask, window, binary_);
  } else {
    binarise<std::uint8_t>(level, threshold, ignore_mask, window, binary_);
  }
  const cv::Mat* current = &binary_;
  if (settings.erode_px > 1) {
    if (erode_kernel_.rows != settings.erode_px) {
      erode_kernel_ = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(settings.erode_px, settings.erode_px));
    }
    cv::erode(*current, eroded_, erode_kernel_);
    if (window != inner) {
      const cv::Rect kept(inner.x - window.x, inner.y - window.y, inner.width, inner.height);
      eroded_(cv::Rect(0, 0, window.width, kept.y)).setTo(0);
      eroded_(cv::Rect(0, kept.y + kept.height, window.width, window.height - kept.y - kept.height)).setTo(0);
      eroded_(cv::Rect(0, kept.y, kept.x, kept.height)).setTo(0);
      eroded_(cv::Rect(kept.x + kept.width, kept.y, window.width - kept.x - kept.width, kept.height)).setTo(0);
    }
    current = &eroded_;
  }
  if (settings.dilate_px > 1) {
    if (dilate_kernel_.rows != settings.dilate_px) {
      dilate_kernel_ = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(settings.dilate_px, settings.dilate_px));
    }
    cv::dilate(*current, opened_, dilate_kernel_);
    current = &opened_;
  }
  const int label_count = labeller_.label(*current);
  if (label_count <= 1) return;

  accumulators_.assign(static_cast<std::size_t>(label_count), Accumulator{});
  for (int label = 1; label < label_count; ++label) {
    accumulators_[static_cast<std::size_t>(label)].min_intensity = std::numeric_limits<double>::max();
  }
  std::vector<std::vector<cv::Point>> pixels;
  if (settings.keep_pixels) pixels.resize(static_cast<std::size_t>(label_count));

  const bool above_minimum = settings.weighting == CentroidWeighting::AboveBlobMinimum;
  const bool intensity_16 = intensity.depth() == CV_16U;
  const bool level_16 = level.depth() == CV_16U;
  // First pass: sums, peaks and (for AboveBlobMinimum) each blob's minimum.
  // Labelled pixels are the foreground of the labelled image: only those are visited.
  const cv::Mat& labelled = *current;
  for (int y = 0; y < window.height; ++y) {
    const int* labels = labeller_.labels().ptr<int>(y);
    const std::uint8_t* foreground = labelled.ptr<std::uint8_t>(y);
    const int iy = window.y + y;
    const std::uint8_t* intensity_row = intensity.ptr<std::uint8_t>(iy);
    const std::uint8_t* level_row = level.ptr<std::uint8_t>(iy);
    for (int x = nextForeground(foreground, 0, window.width); x < window.width;
         x = nextForeground(foreground, x + 1, window.width)) {
      const int label = labels[x];
      Accumulator& a = accumulators_[static_cast<std::size_t>(label)];
      const int ix = window.x + x;
      const double value = rowValue(intensity_row, intensity_16, ix);
      const double level_value = rowValue(level_row, level_16, ix);
      ++a.count;
      a.sum_intensity += value;
      a.sum_level += level_value;
      a.peak_intensity = std::max(a.peak_intensity, value);
      a.peak_level = std::max(a.peak_level, level_value);
      a.min_intensity = std::min(a.min_intensity, value);
      if (value >= settings.full_scale) {
        ++a.saturated;
        a.saturated_x += ix;
        a.saturated_y += iy;
      }
      a.plain_x += x;
      a.plain_y += y;
      a.plain_xx += static_cast<double>(x) * x;
      a.plain_yy += static_cast<double>(y) * y;
      a.plain_xy += static_cast<double>(x) * y;
      if (!above_minimum) {
        const double weight = std::max(0.0, value - settings.weight_level);
        a.weight += weight;
        a.sum_x += weight * ix;
        a.sum_y += weight * iy;
      }
      if (settings.keep_pixels) pixels[static_cast<std::size_t>(label)].emplace_back(ix, iy);
    }
  }
  if (above_minimum) {
    for (int y = 0; y < window.height; ++y) {
      const int* labels = labeller_.labels().ptr<int>(y);
      const std::uint8_t* foreground = labelled.ptr<std::uint8_t>(y);
      const int iy = window.y + y;
      const std::uint8_t* intensity_row = intensity.ptr<std::uint8_t>(iy);
      for (int x = nextForeground(foreground, 0, window.width); x < window.width;
           x = nextForeground(foreground, x + 1, window.width)) {
        const int label = labels[x];
        Accumulator& a = accumulators_[static_cast<std::size_t>(label)];
        const int ix = window.x + x;
        const double weight = rowValue(intensity_row, intensity_16, ix) - a.min_intensity;
        a.weight += weight;
        a.sum_x += weight * ix;
        a.sum_y += weight * iy;
      }
    }
  }

  for (int label = 1; label < label_count; ++label) {
    const Accumulator& a = accumulators_[static_cast<std::size_t>(label)];
    if (a.count < std::max(1, settings.min_area_px)) continue;
    if (settings.max_area_px >= 0 && a.count > settings.max_area_px) continue;
    BlobMeasurement blob;
    const ComponentLabeller::Component& component = labeller_.components()[static_cast<std::size_t>(label)];
    blob.bounding_box = cv::Rect(window.x + component.left, window.y + component.top,
                                 component.right - component.left + 1, component.bottom - component.top + 1);
    blob.area_px = a.count;
    if (a.weight > 0.0) {
      blob.centroid_px = cv::Point2d(a.sum_x / a.weight, a.sum_y / a.weight);
    } else {
      // Flat blob: every pixel weighs the same.
      blob.centroid_px = cv::Point2d(window.x + static_cast<double>(component.sum_x) / component.area,
                                     window.y + static_cast<double>(component.sum_y) / component.area);
    }
    blob.mean_intensity = a.sum_intensity / a.count;
    blob.peak_intensity = a.peak_intensity;
    blob.saturated_fraction = static_cast<double>(a.saturated) / a.count;
    blob.mean_level = a.sum_level / a.count;
    blob.peak_level = a.peak_level;
    if (a.saturated > 0) blob.saturated_centroid_px = cv::Point2d(a.saturated_x / a.saturated, a.saturated_y / a.saturated);
    const double mean_x = a.plain_x / a.count, mean_y = a.plain_y / a.count;
    blob.moment_xx_px2 = a.plain_xx / a.count - mean_x * mean_x;
    blob.moment_yy_px2 = a.plain_yy / a.count - mean_y * mean_y;
    blob.moment_xy_px2 = a.plain_xy / a.count - mean_x * mean_y;
    if (settings.keep_pixels) blob.pixels = std::move(pixels[static_cast<std::size_t>(label)]);
    out.push_back(std::move(blob));
  }
}

}  // namespace docksight::core

namespace docksight::core {

Detection detectionFromBlob(const BlobMeasurement& blob, double full_scale, double certainty,
                            const std::string& detector_id) {
  Detection detection;
  detection.centroid_px = blob.centroid_px;
  detection.area_px = blob.area_px;
  detection.mean_intensity = blob.mean_intensity;
  detection.peak_intensity = blob.peak_intensity;
  detection.full_scale = full_scale;
  detection.saturated_fraction = blob.saturated_fraction;
  detection.bounding_box = blob.bounding_box;
  detection.certainty = certainty;
  detection.detectors = {detector_id};
  return detection;
}

}  // namespace docksight::core
