#include "docksight/detection/colour_contrast.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include "contrast_rows.hpp"

namespace docksight::core {

namespace {

// A clipped pixel reads full scale; two levels of slack (8-bit) cover cameras whose white
// point sits just below it.
int clipLevel(double full_scale) { return static_cast<int>(std::floor(full_scale * (1.0 - 2.0 / 255.0))); }

// A colourless region smaller than this is a speck, too small to show a core's shape: where a
// surface lit through water of the LED's hue turns white, noise leaves such specks at its edge.
constexpr int kMinCoreArea_px = 4;
// An LED's disc clipped in its colour reaches about three core radii (3 to 5 times the core's
// area on the pool scenes, near and far); an area clipped far beyond that is a lit surface.
constexpr int kMaxDiscToCoreArea = 10;
// One LED's core, split by a pixel of noise, makes at most two; more cores in one clipped area
// are several LEDs whose halos touch a surface lit in their colour.
constexpr int kMaxCoresOfOneLed = 2;

// How many pixels of the run [begin, end) of the next or previous row touch column c (8-connected):
// those in [c - 1, c + 1].
inline int touching(int c, int begin, int end) { return std::max(0, std::min(c + 1, end - 1) - std::max(c - 1, begin) + 1); }

}  // namespace

template <typename Pixel>
void ColourContrast::contrastPass(const cv::Mat& bgr, int colour_index, int clip_level, int known_contrast,
                                  cv::Mat& out) {
  const int width = bgr.cols;
  clipped_row_.resize(static_cast<std::size_t>(width));
  colourless_row_.resize(static_cast<std::size_t>(width));
  runs_.reset(bgr.rows);
  clip_runs_.reset(bgr.rows);
  for (int y = 0; y < bgr.rows; ++y) {
    if (detail::contrastRow(bgr.ptr<Pixel>(y), width, colour_index, clip_level, known_contrast, out.ptr<Pixel>(y),
                            clipped_row_.data(), colourless_row_.data())) {
      clip_runs_.addRow(y, clipped_row_.data(), width);
      runs_.addRow(y, colourless_row_.data(), width);
    }
  }
}

// The area clipped in the LED's channel around each colourless region, and the colourless
// area inside each such clipped area.
void ColourContrast::measureClipAreas() {
  clip_runs_.join();
  const std::vector<PixelRuns::Run>& clip_runs = clip_runs_.runs();
  clip_area_.assign(clip_runs.size(), 0);
  colourless_in_clip_.assign(clip_runs.size(), 0);
  for (std::size_t i = 0; i < clip_runs.size(); ++i) {
    clip_area_[static_cast<std::size_t>(clip_runs_.root(static_cast<int>(i)))] += clip_runs[i].end - clip_runs[i].begin;
  }
  // Every colourless run lies inside one clipped run of its row (colourless pixels are clipped).
  const std::vector<PixelRuns::Run>& runs = runs_.runs();
  clip_root_of_run_.resize(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const PixelRuns::Run& run = runs[r];
    int k = clip_runs_.firstOfRow(run.y);
    const int last = clip_runs_.firstOfRow(run.y + 1);
    while (k + 1 < last && clip_runs[static_cast<std::size_t>(k)].end <= run.begin) ++k;
    const int root = clip_runs_.root(k);
    clip_root_of_run_[r] = root;
    colourless_in_clip_[static_cast<std::size_t>(root)] += run.end - run.begin;
  }
}

// Regions are numbered by their first pixel in raster order, i.e. by their first run.
void ColourContrast::labelRegions() {
  runs_.join();
  const std::size_t count = runs_.runs().size();
  region_of_run_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const int root = runs_.root(static_cast<int>(i));
    if (root == static_cast<int>(i)) {
      region_of_run_[i] = static_cast<int>(regions_.size());
      regions_.emplace_back();
    } else {
      region_of_run_[i] = region_of_run_[static_cast<std::size_t>(root)];
    }
  }
}

template <typename Pixel>
void ColourContrast::fillClippedRegions(cv::Mat& out, int full_scale, double min_ring_contrast,
                                        int known_contrast) {
  const int width = out.cols, height = out.rows;
  labelRegions();
  measureClipAreas();
  const std::vector<PixelRuns::Run>& runs = runs_.runs();
  ring_sums_.assign(regions_.size(), 0);
  ring_counts_.assign(regions_.size(), 0);
  ring_coloured_.assign(regions_.size(), 0);
  const auto coloured_level = static_cast<Pixel>(known_contrast);
  // The ring of a region is every unclipped 8-neighbour of its pixels, counted once per clipped
  // pixel it borders. Unclipped pixels keep their contrast, so the order does not matter; the
  // sums are integers, exact as the mean is taken.
  for (int y = 0; y < height; ++y) {
    const int first = runs_.firstOfRow(y);
    const int last = runs_.firstOfRow(y + 1);
    if (first == last) continue;
    const Pixel* here = out.ptr<Pixel>(y);
    // Cursors into the runs of the rows above and below.
    int above = y > 0 ? runs_.firstOfRow(y - 1) : 0;
    const int above_last = y > 0 ? first : 0;
    int below = y + 1 < height ? last : 0;
    const int below_last = y + 1 < height ? runs_.firstOfRow(y + 2) : 0;
    for (int r = first; r < last; ++r) {
      const PixelRuns::Run& run = runs[static_cast<std::size_t>(r)];
      const std::size_t region = static_cast<std::size_t>(region_of_run_[static_cast<std::size_t>(r)]);
      long long sum = 0, count = 0, coloured = 0;
      // In its own row a run's neighbours are the pixels just beyond its ends (unclipped: runs
      // are maximal).
      if (run.begin > 0) {
        sum += here[run.begin - 1];
        ++count;
        coloured += here[run.begin - 1] >= coloured_level;
      }
      if (run.end < width) {
        sum += here[run.end];
        ++count;
        coloured += here[run.end] >= coloured_level;
      }
      const auto adjacent = [&](int ny, int& cursor, int cursor_last) {
        const Pixel* row = out.ptr<Pixel>(ny);
        const int lo = std::max(0, run.begin - 1), hi = std::min(width, run.end + 1);
        while (cursor < cursor_last && runs[static_cast<std::size_t>(cursor)].end <= lo) ++cursor;
        int k = cursor;
        for (int c = lo; c < hi;) {
          if (k < cursor_last && runs[static_cast<std::size_t>(k)].end <= c) {
            ++k;
            continue;
          }
          // Unclipped up to the next clipped run of that row (or the span's end).
          const int gap_end = k < cursor_last ? std::min(hi, runs[static_cast<std::size_t>(k)].begin) : hi;
          for (; c < gap_end; ++c) {
            const int times = touching(c, run.begin, run.end);
            sum += static_cast<long long>(times) * row[c];
            count += times;
            if (row[c] >= coloured_level) coloured += times;
          }
          if (c < hi) c = runs[static_cast<std::size_t>(k)].end;  // skip the clipped run
        }
      };
      if (y > 0) adjacent(y - 1, above, above_last);
      if (y + 1 < height) adjacent(y + 1, below, below_last);
      ring_sums_[region] += sum;
      ring_counts_[region] += count;
      ring_coloured_[region] += coloured;
    }
  }
  clip_root_of_region_.assign(regions_.size(), 0);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    ClippedRegion& region = regions_[static_cast<std::size_t>(region_of_run_[r])];
    region.area_px += runs[r].end - runs[r].begin;
    if (runs_.root(static_cast<int>(r)) != static_cast<int>(r)) continue;
    const auto clip = static_cast<std::size_t>(clip_root_of_run_[r]);
    region.clip_area_px = clip_area_[clip];
    region.colourless_in_clip_px = colourless_in_clip_[clip];
    clip_root_of_region_[static_cast<std::size_t>(region_of_run_[r])] = static_cast<int>(clip);
  }
  for (std::size_t i = 0; i < regions_.size(); ++i) {
    ClippedRegion& region = regions_[i];
    const long long count = ring_counts_[i];
    region.ring_contrast = count > 0 ? static_cast<double>(ring_sums_[i]) / static_cast<double>(count) : 0.0;
    // A region with no ring fills the whole frame: nothing says it is an LED. Near, an LED's
    // white core is ringed by the blend into its halo, whose contrast is low although the halo
    // beyond it is clipped in the LED's colour; a white surface is clipped white almost to its
    // edge.
    const bool coloured_halo = region.clip_area_px - region.colourless_in_clip_px >= region.colourless_in_clip_px;
    // Most of the ring in the LED's colour, though its mean is not: a pixel or two of noise
    // short of clipping beside the core read white.
    const bool mostly_coloured_ring = 2 * ring_coloured_[i] >= count;
    region.led_core = count > 0 && region.area_px >= kMinCoreArea_px &&
                      (region.ring_contrast >= min_ring_contrast || mostly_coloured_ring || coloured_halo);
  }
  core_area_in_clip_.assign(clip_area_.size(), 0);
  cores_in_clip_.assign(clip_area_.size(), 0);
  for (std::size_t i = 0; i < regions_.size(); ++i) {
    if (!regions_[i].led_core) continue;
    const auto clip = static_cast<std::size_t>(clip_root_of_region_[i]);
    core_area_in_clip_[clip] += regions_[i].area_px;
    ++cores_in_clip_[clip];
  }
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const PixelRuns::Run& run = runs[r];
    ClippedRegion& region = regions_[static_cast<std::size_t>(region_of_run_[r])];
    const Pixel fill = region.led_core ? static_cast<Pixel>(full_scale)
                                       : static_cast<Pixel>(std::lround(region.ring_contrast));
    Pixel* row = out.ptr<Pixel>(run.y);
    std::fill(row + run.begin, row + run.end, fill);
  }
  // An area clipped in the LED's colour around one core (two: a core split by noise), at most
  // kMaxDiscToCoreArea times their area, is their LED's saturated disc: the blend from the halo
  // into the white core understates the contrast, and left so it would cut the halo off the
  // core as a ring of fragments. It becomes full scale less one level, so that the core stays
  // the blob's saturated part and the disc its halo; each row of the disc is filled from its
  // first clipped pixel to its last, so that pixels noise left just short of clipping are too.
  // An area around more cores, or far larger than its cores (LEDs whose halos touch a surface
  // lit in their colour), keeps its measured contrast.
  const std::vector<PixelRuns::Run>& clip_runs = clip_runs_.runs();
  const Pixel disc_level = static_cast<Pixel>(full_scale - 1);
  const auto is_disc = [&](std::size_t clip) {
    const int cores = cores_in_clip_[clip];
    return cores > 0 && cores <= kMaxCoresOfOneLed && clip_area_[clip] <= kMaxDiscToCoreArea * core_area_in_clip_[clip];
  };
  span_row_.assign(clip_runs.size(), -1);
  span_end_.assign(clip_runs.size(), 0);
  for (int y = 0; y < height; ++y) {
    const int first = clip_runs_.firstOfRow(y), last = clip_runs_.firstOfRow(y + 1);
    for (int r = first; r < last; ++r) {  // each disc's last clipped pixel in this row
      const auto clip = static_cast<std::size_t>(clip_runs_.root(r));
      if (!is_disc(clip)) continue;
      span_end_[clip] = span_row_[clip] == y ? std::max(span_end_[clip], clip_runs[static_cast<std::size_t>(r)].end)
                                             : clip_runs[static_cast<std::size_t>(r)].end;
      span_row_[clip] = y;
    }
    Pixel* row = out.ptr<Pixel>(y);
    for (int r = first; r < last; ++r) {  // filled from its first, once
      const auto clip = static_cast<std::size_t>(clip_runs_.root(r));
      if (!is_disc(clip) || span_end_[clip] < 0) continue;
      for (int x = clip_runs[static_cast<std::size_t>(r)].begin; x < span_end_[clip]; ++x) row[x] = std::max(row[x], disc_level);
      span_end_[clip] = -1;
    }
  }
}

void ColourContrast::compute(const cv::Mat& bgr, int colour_index, double full_scale,
                             double min_ring_contrast_fraction, cv::Mat& out) {
  const bool sixteen = bgr.depth() == CV_16U;
  out.create(bgr.size(), sixteen ? CV_16UC1 : CV_8UC1);
  regions_.clear();
  const int clip_level = clipLevel(full_scale);
  const int scale = static_cast<int>(full_scale);
  const double min_ring = min_ring_contrast_fraction * full_scale;
  // A pixel clipped in the LED's channel that still shows this contrast is known to hold the
  // LED's colour (a halo, a surface lit through water of the LED's hue) and keeps it.
  const int known_contrast = static_cast<int>(std::ceil(min_ring));
  if (sixteen) {
    contrastPass<std::uint16_t>(bgr, colour_index, clip_level, known_contrast, out);
    if (!runs_.runs().empty()) fillClippedRegions<std::uint16_t>(out, scale, min_ring, known_contrast);
  } else {
    contrastPass<std::uint8_t>(bgr, colour_index, clip_level, known_contrast, out);
    if (!runs_.runs().empty()) fillClippedRegions<std::uint8_t>(out, scale, min_ring, known_contrast);
  }
}

}  // namespace docksight::core
