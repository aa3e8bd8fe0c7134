#include "gradient_rows.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "docksight/row_kernel.hpp"

namespace docksight::plugins::gradient::rows {

// Every loop below writes arrays that none of its inputs overlap (the callers own separate
// buffers); `#pragma GCC ivdep` says so to the vectoriser, which would otherwise give up on the
// five-row loop's many run-time overlap checks.

namespace {

// Adding then subtracting 1.5 * 2^23 rounds a float in [0, 2^22) to the nearest integer, ties to
// even, in the default rounding mode: the rounding of cvRound (and of the SIMD conversions
// cv::convertScaleAbs and cv::blur use) in a form the compiler vectorises.
constexpr float kRoundingBias = 12582912.0f;

inline int roundedNonNegative(float value) {
  return static_cast<int>((value + kRoundingBias) - kRoundingBias);
}


template <typename Pixel, typename Sum>
__attribute__((always_inline)) inline void verticalPass(const Pixel* const r[5], int count, Sum* smooth,
                                                        Sum* deriv) {
  const Pixel* __restrict r0 = r[0];
  const Pixel* __restrict r1 = r[1];
  const Pixel* __restrict r2 = r[2];
  const Pixel* __restrict r3 = r[3];
  const Pixel* __restrict r4 = r[4];
  Sum* __restrict s = smooth;
  Sum* __restrict d = deriv;
  #pragma GCC ivdep
  for (int x = 0; x < count; ++x) {
    const int a = r0[x], b = r1[x], c = r2[x], e = r3[x], f = r4[x];
    s[x] = static_cast<Sum>(a + f + 4 * (b + e) + 6 * c);
    d[x] = static_cast<Sum>((f - a) + 2 * (e - b));
  }
}

template <typename Sum>
__attribute__((always_inline)) inline void horizontalPass(const Sum* smooth, const Sum* deriv, int count,
                                                          float scale, std::uint8_t* out) {
  const Sum* __restrict s = smooth;
  const Sum* __restrict d = deriv;
  std::uint8_t* __restrict o = out;
  #pragma GCC ivdep
  for (int x = 0; x < count; ++x) {
    const int dx = (s[x + 2] - s[x - 2]) + 2 * (s[x + 1] - s[x - 1]);
    const int dy = d[x - 2] + d[x + 2] + 4 * (d[x - 1] + d[x + 1]) + 6 * d[x];
    // The caller keeps |dx| * scale below 2^22 (kMaxScaledDerivative), the rounding's range.
    const int gx = std::min(255, roundedNonNegative(static_cast<float>(std::abs(dx)) * scale));
    const int gy = std::min(255, roundedNonNegative(static_cast<float>(std::abs(dy)) * scale));
    o[x] = static_cast<std::uint8_t>(std::min(255, gx + gy));
  }
}

// round(a / 2^shift), ties to even, for 0 <= a and a + 2^shift < 2^15: exactly what the float
// path computes for scale = 2^-shift (the product is exact), in 16-bit lanes.
inline int shiftedRounded(int a, int shift, int half_minus_one) {
  return (a + half_minus_one + ((a >> shift) & 1)) >> shift;
}

}  // namespace

DOCKSIGHT_ROW_KERNEL
void sobel5HorizontalShift(const std::int16_t* smooth, const std::int16_t* deriv, int count, int shift,
                           std::uint8_t* out) {
  // GNU vector types: the vectoriser alone would widen the variable shifts to 32-bit lanes.
  using I16x16 = std::int16_t __attribute__((vector_size(32)));
  using U16x16 = std::uint16_t __attribute__((vector_size(32)));
  using U8x16 = std::uint8_t __attribute__((vector_size(16)));
  const auto half_minus_one = static_cast<std::uint16_t>((1 << (shift - 1)) - 1);
  const U16x16 limit = U16x16{} + 255;
  int x = 0;
  for (; x + 16 <= count; x += 16) {
    // Written out without helper functions: a 32-byte vector may not cross a call in the
    // baseline clone's ABI.
    I16x16 s_m2, s_m1, s_p1, s_p2, d_m2, d_m1, d_0, d_p1, d_p2;
    std::memcpy(&s_m2, smooth + x - 2, sizeof s_m2);
    std::memcpy(&s_m1, smooth + x - 1, sizeof s_m1);
    std::memcpy(&s_p1, smooth + x + 1, sizeof s_p1);
    std::memcpy(&s_p2, smooth + x + 2, sizeof s_p2);
    std::memcpy(&d_m2, deriv + x - 2, sizeof d_m2);
    std::memcpy(&d_m1, deriv + x - 1, sizeof d_m1);
    std::memcpy(&d_0, deriv + x, sizeof d_0);
    std::memcpy(&d_p1, deriv + x + 1, sizeof d_p1);
    std::memcpy(&d_p2, deriv + x + 2, sizeof d_p2);
    const I16x16 dx = (s_p2 - s_m2) + ((s_p1 - s_m1) << 1);
    const I16x16 dy = d_m2 + d_p2 + ((d_m1 + d_p1) << 2) + (d_0 << 2) + (d_0 << 1);
    const U16x16 ax = reinterpret_cast<U16x16>(dx < 0 ? -dx : dx);
    const U16x16 ay = reinterpret_cast<U16x16>(dy < 0 ? -dy : dy);
    U16x16 gx = (ax + half_minus_one + ((ax >> shift) & 1)) >> shift;
    U16x16 gy = (ay + half_minus_one + ((ay >> shift) & 1)) >> shift;
    gx = gx > limit ? limit : gx;
    gy = gy > limit ? limit : gy;
    const U16x16 sum = gx + gy;
    const U8x16 g = __builtin_convertvector(sum > limit ? limit : sum, U8x16);
    std::memcpy(out + x, &g, sizeof g);
  }
  for (; x < count; ++x) {
    const int dx = (smooth[x + 2] - smooth[x - 2]) + 2 * (smooth[x + 1] - smooth[x - 1]);
    const int dy = deriv[x - 2] + deriv[x + 2] + 4 * (deriv[x - 1] + deriv[x + 1]) + 6 * deriv[x];
    const int gx = std::min(255, shiftedRounded(std::abs(dx), shift, half_minus_one));
    const int gy = std::min(255, shiftedRounded(std::abs(dy), shift, half_minus_one));
    out[x] = static_cast<std::uint8_t>(std::min(255, gx + gy));
  }
}

DOCKSIGHT_ROW_KERNEL
void sobel5Vertical(const std::uint8_t* const r[5], int count, std::int16_t* smooth, std::int16_t* deriv) {
  verticalPass(r, count, smooth, deriv);
}

DOCKSIGHT_ROW_KERNEL
void sobel5Vertical(const std::uint16_t* const r[5], int count, std::int32_t* smooth, std::int32_t* deriv) {
  verticalPass(r, count, smooth, deriv);
}

DOCKSIGHT_ROW_KERNEL
void sobel5Horizontal(const std::int16_t* smooth, const std::int16_t* deriv, int count, float scale,
                      std::uint8_t* out) {
  horizontalPass(smooth, deriv, count, scale, out);
}

DOCKSIGHT_ROW_KERNEL
void sobel5Horizontal(const std::int32_t* smooth, const std::int32_t* deriv, int count, float scale,
                      std::uint8_t* out) {
  horizontalPass(smooth, deriv, count, scale, out);
}

DOCKSIGHT_ROW_KERNEL
void sumColumns(const std::uint8_t* const* rows, int row_count, int count, std::uint16_t* sum) {
  std::uint16_t* __restrict total = sum;
  const std::uint8_t* __restrict first = rows[0];
  #pragma GCC ivdep
  for (int x = 0; x < count; ++x) total[x] = first[x];
  for (int k = 1; k < row_count; ++k) {
    const std::uint8_t* __restrict row = rows[k];
    #pragma GCC ivdep
    for (int x = 0; x < count; ++x) total[x] = static_cast<std::uint16_t>(total[x] + row[x]);
  }
}

DOCKSIGHT_ROW_KERNEL
void boxMean(const std::uint16_t* sum, int count, int radius, float inverse_area, std::uint16_t* scratch,
             std::uint8_t* out) {
  // A box of at most 15 x 15 8-bit values sums to at most 57375: 16 bits hold every sum.
  std::uint16_t* __restrict total = scratch;
  std::uint8_t* __restrict o = out;
  const std::uint16_t* __restrict left = sum - radius;
  #pragma GCC ivdep
  for (int x = 0; x < count; ++x) total[x] = left[x];
  for (int k = 1; k <= 2 * radius; ++k) {
    const std::uint16_t* __restrict column = left + k;
    #pragma GCC ivdep
    for (int x = 0; x < count; ++x) total[x] = static_cast<std::uint16_t>(total[x] + column[x]);
  }
  #pragma GCC ivdep
  for (int x = 0; x < count; ++x) {
    o[x] = static_cast<std::uint8_t>(roundedNonNegative(static_cast<float>(total[x]) * inverse_area));
  }
}

namespace {

// An OR over blocks of 64 pixels (a reduction the vectoriser takes), one test per block, so that a
// row with content near its start costs little.
template <typename Pixel>
__attribute__((always_inline)) inline bool allZeroOf(const Pixel* __restrict row, int count) {
  constexpr int kBlock = 64;
  int x = 0;
  for (; x + kBlock <= count; x += kBlock) {
    Pixel any = 0;
    for (int k = 0; k < kBlock; ++k) any |= row[x + k];
    if (any != 0) return false;
  }
  Pixel any = 0;
  for (; x < count; ++x) any |= row[x];
  return any == 0;
}

}  // namespace

DOCKSIGHT_ROW_KERNEL
bool allZero(const std::uint8_t* row, int count) { return allZeroOf(row, count); }

DOCKSIGHT_ROW_KERNEL
bool allZero(const std::uint16_t* row, int count) { return allZeroOf(row, count); }

}  // namespace docksight::plugins::gradient::rows
