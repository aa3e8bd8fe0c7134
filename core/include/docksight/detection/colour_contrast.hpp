#pragma once
// The colour-contrast channel for coloured LEDs: how much more of the LED's colour a pixel
// holds than of either other colour, C = L - max(O1, O2), clipped at 0. Water with a
// green-brown cast, pool walls and a lit white surface hold about as much blue as green or
// red, or less, and fall to (almost) nothing; a blue LED's halo stays.
//
// A sensor that clips loses the colour: an LED's core is saturated white, and the pixels
// where the LED's channel clipped understate the contrast.
// - A clipped pixel that still shows min_ring_contrast_fraction of full scale (a halo clipped
//   in the LED's channel alone; a surface lit through water of the LED's hue) keeps its
//   contrast: it is known to hold the LED's colour, and it does not join a core to a surface.
// - The colourless ones (clipped, less contrast than that) are filled per connected region
//   from the contrast just outside it, the region's ring. A region of at least a few pixels
//   is an LED core and becomes full scale when its ring holds the LED's colour (mean ring
//   contrast at least that fraction, or at least half the ring's pixels reach it: noise leaves
//   a pixel or two beside a core just short of clipping) or when the area clipped in the LED's
//   channel around it is mostly coloured (near, the blend from the halo into the core rings it
//   with low contrast). Otherwise (a lit white surface, a white reflection, a speck of noise)
//   it takes its ring's contrast and disappears.
// - The area clipped in the LED's channel around one core (or two: a core split by noise), when
//   it is at most a few times their area, is their LED's saturated disc and becomes full scale
//   less one level (the core stays the only saturated part, so the blob is a core in its halo):
//   left as measured, the blend would cut the halo off the core as a ring of fragments.
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "docksight/detection/pixel_runs.hpp"

namespace docksight::core {

class ColourContrast final {
 public:
  // `bgr`: CV_8UC3 or CV_16UC3; `colour_index`: 0 blue, 1 green, 2 red; `full_scale`: the
  // largest pixel value (2^significant_bits - 1). `out` becomes the single-channel contrast
  // image of the same depth.
  void compute(const cv::Mat& bgr, int colour_index, double full_scale, double min_ring_contrast_fraction,
               cv::Mat& out);

  // Regions where the LED's channel clipped in the last frame, and how each was filled.
  struct ClippedRegion {
    int area_px = 0;
    double ring_contrast = 0.0;  // mean contrast of the pixels bordering the region
    bool led_core = false;       // filled with full scale
    int clip_area_px = 0;        // the area clipped in the LED's channel that holds it
    int colourless_in_clip_px = 0;  // the colourless area inside that clipped area
  };
  const std::vector<ClippedRegion>& lastClippedRegions() const { return regions_; }

 private:
  template <typename Pixel>
  void contrastPass(const cv::Mat& bgr, int colour_index, int clip_level, int known_contrast, cv::Mat& out);
  void measureClipAreas();
  void labelRegions();
  template <typename Pixel>
  // `known_contrast`: min_ring_contrast rounded up, the level a ring pixel must reach to count
  // as coloured (the one contrastPass was given).
  void fillClippedRegions(cv::Mat& out, int full_scale, double min_ring_contrast, int known_contrast);

  // Reused between frames so that a frame allocates (almost) nothing.
  std::vector<std::uint8_t> clipped_row_;     // per pixel of one row: 1 where the LED channel clipped
  std::vector<std::uint8_t> colourless_row_;  // 1 where it clipped and the contrast is below the core's
  PixelRuns clip_runs_;                       // every pixel clipped in the LED's channel
  std::vector<int> clip_area_, colourless_in_clip_;  // per clipped area, by its root run
  std::vector<int> clip_root_of_run_;                // per colourless run
  std::vector<int> clip_root_of_region_;             // per colourless region
  std::vector<int> core_area_in_clip_, cores_in_clip_;  // per clipped area: the LED cores inside it
  std::vector<int> span_row_, span_end_;                 // per clipped area: its span in the row filled
  // The clipped pixels as runs: a lit white surface clips tens of thousands of pixels in a few
  // hundred runs, which are labelled, ringed and filled as such.
  PixelRuns runs_;
  std::vector<int> region_of_run_;
  std::vector<long long> ring_sums_, ring_counts_, ring_coloured_;  // per region (coloured: at least the core's contrast)
  std::vector<ClippedRegion> regions_;
};

}  // namespace docksight::core
