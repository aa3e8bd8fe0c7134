#pragma once
// Row kernels of the fused gradient image: the 5x5 Sobel's vertical and horizontal passes,
// |dx| * scale + |dy| * scale rounded and saturated as cv::convertScaleAbs and cv::add do, and
// the normalised box blur's column sums and rounded mean as cv::blur computes them for 8-bit
// images. Each kernel is one plain loop over a row span; the build compiles each twice (AVX2 and
// the baseline) and picks one at load time, so that the same source serves every x86-64 CPU.
#include <cstdint>

namespace docksight::plugins::gradient::rows {

// The 8-bit horizontal pass for scale = 2^-shift, 1 <= shift <= kMaxShift (the default scale
// 1/8 among them), in integer arithmetic: the same values as sobel5Horizontal.
inline constexpr int kMaxShift = 13;
void sobel5HorizontalShift(const std::int16_t* smooth, const std::int16_t* deriv, int count, int shift,
                           std::uint8_t* out);

// Vertical Sobel pass over `count` columns of five consecutive (border-resolved) image rows
// r[0..4]: smooth = [1 4 6 4 1] (for dx), deriv = [-1 -2 0 2 1] (for dy). 8-bit rows fit 16-bit
// sums; 16-bit rows need 32 bits.
void sobel5Vertical(const std::uint8_t* const r[5], int count, std::int16_t* smooth, std::int16_t* deriv);
void sobel5Vertical(const std::uint16_t* const r[5], int count, std::int32_t* smooth, std::int32_t* deriv);

// Horizontal pass: `smooth` and `deriv` point at the first output column and are readable two
// columns either side. out = min(255, round8(|dx| * scale) + round8(|dy| * scale)), with the
// product in float as cv::convertScaleAbs computes it (every 16-bit derivative, at most
// 48 * 65535, is exact in float, as in cv::Sobel's CV_32F output).
// The largest |dx| * scale the horizontal pass may meet (the range of its rounding).
inline constexpr double kMaxScaledDerivative = 4194304.0;  // 2^22
void sobel5Horizontal(const std::int16_t* smooth, const std::int16_t* deriv, int count, float scale,
                      std::uint8_t* out);
void sobel5Horizontal(const std::int32_t* smooth, const std::int32_t* deriv, int count, float scale,
                      std::uint8_t* out);

// sum[x] = rows[0][x] + ... + rows[row_count - 1][x].
void sumColumns(const std::uint8_t* const* rows, int row_count, int count, std::uint16_t* sum);

// out[x] = round((sum[x - radius] + ... + sum[x + radius]) * inverse_area) for x in [0, count):
// `sum` points at the first output column and is readable `radius` columns either side.
// `scratch` holds `count` values.
void boxMean(const std::uint16_t* sum, int count, int radius, float inverse_area, std::uint16_t* scratch,
             std::uint8_t* out);

// Whether row[0 .. count) is all zero: where a colour-contrast channel holds nothing (most of a
// frame of coloured LEDs), the gradient and its blur are zero too and need no computing.
bool allZero(const std::uint8_t* row, int count);
bool allZero(const std::uint16_t* row, int count);

}  // namespace docksight::plugins::gradient::rows
