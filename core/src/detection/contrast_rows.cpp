#include "contrast_rows.hpp"

#include "docksight/row_kernel.hpp"

namespace docksight::core::detail {

namespace {

// The colour index is a template argument so that each loop reads fixed offsets of the
// 3-pixel group, which the vectoriser turns into shuffles; a run-time index would not
// vectorise. Plain loops, written for the vectoriser: no intrinsics, no early exit.
template <int kColour, typename Pixel>
__attribute__((always_inline)) inline bool contrastRowFor(const Pixel* __restrict bgr, int width, int clip_level,
                                                           int known_contrast, Pixel* __restrict out,
                                                           std::uint8_t* __restrict clipped,
                                                           std::uint8_t* __restrict colourless) {
  constexpr int kOther1 = (kColour + 1) % 3;
  constexpr int kOther2 = (kColour + 2) % 3;
  // Arithmetic in the pixel type, so that the vectoriser keeps 16 or 32 pixels a register
  // (in int it widens every lane fourfold); the clip level fits: it is at most full scale.
  const Pixel clip = static_cast<Pixel>(clip_level);
  const Pixel known = static_cast<Pixel>(known_contrast);
  std::uint8_t any = 0;
  for (int x = 0; x < width; ++x) {
    const Pixel led = bgr[3 * x + kColour];
    const Pixel o1 = bgr[3 * x + kOther1];
    const Pixel o2 = bgr[3 * x + kOther2];
    const Pixel others = o1 > o2 ? o1 : o2;
    const Pixel contrast = static_cast<Pixel>(led > others ? led - others : 0);  // saturating subtraction
    out[x] = contrast;
    const std::uint8_t clipped_here = led >= clip ? 1 : 0;
    clipped[x] = clipped_here;
    colourless[x] = static_cast<std::uint8_t>(clipped_here & (contrast < known ? 1 : 0));
    any |= clipped_here;
  }
  return any != 0;
}

template <typename Pixel>
__attribute__((always_inline)) inline bool contrastRowAny(const Pixel* bgr, int width, int colour_index,
                                                           int clip_level, int known_contrast, Pixel* out,
                                                           std::uint8_t* clipped, std::uint8_t* colourless) {
  switch (colour_index) {
    case 0: return contrastRowFor<0>(bgr, width, clip_level, known_contrast, out, clipped, colourless);
    case 1: return contrastRowFor<1>(bgr, width, clip_level, known_contrast, out, clipped, colourless);
    default: return contrastRowFor<2>(bgr, width, clip_level, known_contrast, out, clipped, colourless);
  }
}

}  // namespace

DOCKSIGHT_ROW_KERNEL bool contrastRow(const std::uint8_t* bgr, int width, int colour_index, int clip_level,
                                      int known_contrast, std::uint8_t* out, std::uint8_t* clipped,
                                      std::uint8_t* colourless) {
  return contrastRowAny(bgr, width, colour_index, clip_level, known_contrast, out, clipped, colourless);
}

DOCKSIGHT_ROW_KERNEL bool contrastRow(const std::uint16_t* bgr, int width, int colour_index, int clip_level,
                                      int known_contrast, std::uint16_t* out, std::uint8_t* clipped,
                                      std::uint8_t* colourless) {
  return contrastRowAny(bgr, width, colour_index, clip_level, known_contrast, out, clipped, colourless);
}

}  // namespace docksight::core::detail
