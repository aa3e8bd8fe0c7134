#pragma once
// One row of the colour-contrast channel in one pass over the interleaved BGR pixels (private
// to the detection sources): compiled per instruction set, so that the stride-3 reads
// vectorise with AVX2 where the CPU has it.
#include <cstdint>

namespace docksight::core::detail {

// For x in [0, width): out[x] = max(0, C - max(O1, O2)) with C the pixel's channel
// `colour_index` (0 blue, 1 green, 2 red) and O1, O2 the other two; clipped[x] = 1 where
// C >= clip_level, else 0; colourless[x] = 1 where it clipped and out[x] < known_contrast (the
// pixel no longer shows the LED's colour: a white core, a white surface), else 0. A pixel
// clipped in C that still shows known_contrast keeps its contrast. Returns whether any pixel
// of the row clipped.
bool contrastRow(const std::uint8_t* bgr, int width, int colour_index, int clip_level, int known_contrast,
                 std::uint8_t* out, std::uint8_t* clipped, std::uint8_t* colourless);
bool contrastRow(const std::uint16_t* bgr, int width, int colour_index, int clip_level, int known_contrast,
                 std::uint16_t* out, std::uint8_t* clipped, std::uint8_t* colourless);

}  // namespace docksight::core::detail
