#include "sensor_model.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "random.hpp"

namespace docksight::core::simulator {

double dnPerElectron(int bit_depth, double gain_db) {
  const double full_scale = static_cast<double>((1u << bit_depth) - 1u);
  return full_scale / kFullWell_e * std::pow(10.0, gain_db / 20.0);
}

void bloom(ElectronImage& image, double spill_fraction) {
  const cv::Rect box = image.dirty();
  if (box.area() == 0) return;
  const auto full = static_cast<float>(kFullWell_e);
  const std::vector<float>& base = image.rowBase();
  std::vector<float> excess(static_cast<std::size_t>(box.height));
  for (int x = box.x; x < box.x + box.width; ++x) {
    bool any = false;
    for (int k = 0; k < box.height; ++k) {
      const int y = box.y + k;
      float* value = image.addedRow(y) + x;
      const float total = base[static_cast<std::size_t>(y)] + *value;
      if (total > full) {
        excess[static_cast<std::size_t>(k)] = static_cast<float>(spill_fraction) * (total - full);
        *value = full - base[static_cast<std::size_t>(y)];
        any = true;
      } else {
        excess[static_cast<std::size_t>(k)] = 0.0f;
      }
    }
    if (!any) continue;
    // Half the spilled charge runs down the column and half up, filling pixels to full well
    // on its way; what leaves the dirty box is lost (it was drained).
    for (int direction : {1, -1}) {
      float carry = 0.0f;
      for (int step = 0; step < box.height; ++step) {
        const int k = direction > 0 ? step : box.height - 1 - step;
        const int y = box.y + k;
        float* value = image.addedRow(y) + x;
        const float room = full - (base[static_cast<std::size_t>(y)] + *value);
        if (carry > 0.0f && room > 0.0f) {
          const float moved = std::min(carry, room);
          *value += moved;
          carry -= moved;
        }
        carry += 0.5f * excess[static_cast<std::size_t>(k)];
      }
    }
  }
}

namespace {

template <typename Pixel>
void quantiseRow(const std::vector<float>& dn, Pixel* out, float full_scale) {
  for (std::size_t x = 0; x < dn.size(); ++x) {
    const float v = std::clamp(dn[x], 0.0f, full_scale);
    out[x] = static_cast<Pixel>(v + 0.5f);
  }
}

// Analogue line: shifted by a sub-pixel amount (linear interpolation) and low-passed by the
// video bandwidth (1-2-1 kernel).
void analogueRow(std::vector<float>& row, std::vector<float>& scratch, double shift_px) {
  const int n = static_cast<int>(row.size());
  scratch.resize(row.size());
  const int whole = static_cast<int>(std::floor(shift_px));
  const auto frac = static_cast<float>(shift_px - whole);
  for (int x = 0; x < n; ++x) {
    const int a = std::clamp(x - whole, 0, n - 1);
    const int b = std::clamp(x - whole - 1, 0, n - 1);
    scratch[static_cast<std::size_t>(x)] = (1.0f - frac) * row[static_cast<std::size_t>(a)] + frac * row[static_cast<std::size_t>(b)];
  }
  for (int x = 0; x < n; ++x) {
    const float left = scratch[static_cast<std::size_t>(std::max(x - 1, 0))];
    const float right = scratch[static_cast<std::size_t>(std::min(x + 1, n - 1))];
    row[static_cast<std::size_t>(x)] = 0.25f * left + 0.5f * scratch[static_cast<std::size_t>(x)] + 0.25f * right;
  }
}

}  // namespace

cv::Mat readOut(const ElectronImage& image, const SensorReadout& readout) {
  const int width = image.width();
  const int height = image.height();
  const int bits = readout.analogue_interlaced ? 8 : readout.bit_depth;
  const bool eight_bit = bits == 8;
  cv::Mat out(height, width, eight_bit ? CV_8UC1 : CV_16UC1);
  const auto full_scale = static_cast<float>((1u << bits) - 1u);
  const auto gain = static_cast<float>(dnPerElectron(bits, readout.gain_db));
  const auto full = static_cast<float>(kFullWell_e);
  const auto dark = static_cast<float>(kDarkCurrent_e_per_s * readout.exposure_s);
  const auto read2 = static_cast<float>(kReadNoise_e * kReadNoise_e);
  const float noise_on = readout.noise ? 1.0f : 0.0f;
  NormalStream normal(readout.noise_seed);
  NormalStream analogue(readout.noise_seed ^ 0xA5A5A5A5A5A5A5A5ull);
  const double field_offset = readout.noise ? analogue.next() * kAnalogueFieldOffset_px : kAnalogueFieldOffset_px;
  const auto analogue_sigma = static_cast<float>(kAnalogueNoise_fraction * full_scale);
  std::vector<float> row(static_cast<std::size_t>(width));
  std::vector<float> factors(static_cast<std::size_t>(width), 1.0f);
  const bool clutter = readout.clutter != nullptr && readout.clutter->enabled();
  std::vector<float> scratch;
  const std::vector<float>& base = image.rowBase();
  const FixedPattern* pattern =
      readout.fixed_pattern != nullptr && !readout.fixed_pattern->empty() ? readout.fixed_pattern : nullptr;
  std::vector<float> fixed_e;  // the pattern's offset and hot pixels' charge of one row
  if (pattern) fixed_e.resize(static_cast<std::size_t>(width));
  const auto exposure_s = static_cast<float>(readout.exposure_s);
  for (int y = 0; y < height; ++y) {
    const float background = base[static_cast<std::size_t>(y)];
    if (clutter) readout.clutter->rowFactors(y, factors.data());
    if (pattern) {
      // Every pixel differs from its neighbours, so every row takes the per-pixel path.
      const float* gains = pattern->gainRow(y);
      const float* offsets = pattern->offsetRow_e(y);
      if (offsets) {
        std::copy(offsets, offsets + width, fixed_e.begin());
      } else {
        std::fill(fixed_e.begin(), fixed_e.end(), 0.0f);
      }
      for (const HotPixel& hot : pattern->hotPixelsOfRow(y))
        fixed_e[static_cast<std::size_t>(hot.column)] += hot.dark_current_e_per_s * exposure_s;
      const float* added = image.rowTouched(y) ? image.addedRow(y) : nullptr;
      for (int x = 0; x < width; ++x) {
        float photo = background * factors[static_cast<std::size_t>(x)] + (added ? added[x] : 0.0f);
        if (gains) photo *= gains[x];
        const float e = std::max(std::min(photo + fixed_e[static_cast<std::size_t>(x)], full), 0.0f) + dark;
        const float sigma = std::sqrt(e + read2) * noise_on;
        row[static_cast<std::size_t>(x)] = (e + sigma * normal.next()) * gain;
      }
    } else if (!image.rowTouched(y)) {
      // Background only: the row's noise level serves every pixel (clutter changes it by a
      // few percent at most).
      const float e_row = std::min(background, full) + dark;
      const float sigma = std::sqrt(e_row + read2) * gain * noise_on;
      if (clutter) {
        for (int x = 0; x < width; ++x) {
          const float e = std::min(background * factors[static_cast<std::size_t>(x)], full) + dark;
          row[static_cast<std::size_t>(x)] = e * gain + sigma * normal.next();
        }
      } else {
        const float mean = e_row * gain;
        for (int x = 0; x < width; ++x) row[static_cast<std::size_t>(x)] = mean + sigma * normal.next();
      }
    } else {
      const float* added = image.addedRow(y);
      for (int x = 0; x < width; ++x) {
        const float e = std::min(background * factors[static_cast<std::size_t>(x)] + added[x], full) + dark;
        const float sigma = std::sqrt(e + read2) * noise_on;
        row[static_cast<std::size_t>(x)] = (e + sigma * normal.next()) * gain;
      }
    }
    if (readout.analogue_interlaced) {
      const double jitter = readout.noise ? analogue.next() * kAnalogueLineJitter_px : 0.0;
      analogueRow(row, scratch, jitter + ((y & 1) != 0 ? field_offset : 0.0));
      const float sigma = analogue_sigma * noise_on;
      for (float& value : row) value += sigma * analogue.next();
    }
    if (eight_bit) {
      quantiseRow(row, out.ptr<std::uint8_t>(y), full_scale);
    } else {
      quantiseRow(row, out.ptr<std::uint16_t>(y), full_scale);
    }
  }
  return out;
}

}  // namespace docksight::core::simulator
