#pragma once
// The camera sensor: photo-electrons to digital numbers. Shot noise, read noise and dark
// current; full-well saturation with vertical blooming (CCD); gain; 8/12/16-bit quantisation;
// and the report's noisy interlaced analogue backup camera. Constants describe the report's
// SubC uLux (a QImaging Retiga 1350B: Sony ICX205 CCD, 6.45 um pixels, cooled, 12-bit).
#include <cstdint>

#include <opencv2/core/mat.hpp>

#include "background_clutter.hpp"
#include "electron_image.hpp"
#include "fixed_pattern.hpp"

namespace docksight::core::simulator {

inline constexpr double kFullWell_e = 18000.0;        // ICX205 full-well capacity
inline constexpr double kReadNoise_e = 8.0;           // RMS, at the camera's slow readout
inline constexpr double kDarkCurrent_e_per_s = 0.5;   // cooled CCD
inline constexpr double kMaxGain_db = 24.0;
// Share of the charge above full well that spills into the pixels above and below (the rest
// is drained); it is what merges over-exposed LEDs into one blob (report section 2).
inline constexpr double kBloomSpillFraction = 0.5;
// Analogue mode (Shark Marine SV-DSP-ZOOM2 over NTSC, report Figure 15): extra noise from the
// transmission, line-to-line timing jitter and the odd field's offset, and the limited
// horizontal bandwidth.
inline constexpr double kAnalogueNoise_fraction = 0.02;  // of full scale, RMS
inline constexpr double kAnalogueLineJitter_px = 0.35;   // RMS horizontal shift per line
inline constexpr double kAnalogueFieldOffset_px = 0.6;   // odd field versus even field

struct SensorReadout final {
  double exposure_s = 0.01;
  double gain_db = 0.0;
  int bit_depth = 8;
  bool noise = true;
  bool analogue_interlaced = false;
  std::uint64_t noise_seed = 1;
  const BackgroundClutter* clutter = nullptr;  // multiplies the background when set
  // The sensor's per-pixel gain, offset and hot pixels, applied to the charge before the
  // noise; nullptr or empty: a uniform sensor.
  const FixedPattern* fixed_pattern = nullptr;
};

// Digital numbers per electron at this gain and bit depth (full well = full scale at 0 dB).
double dnPerElectron(int bit_depth, double gain_db);

// Spills `spill_fraction` of the charge above full well along columns inside the image's dirty
// box (half up, half down); the rest is drained.
void bloom(ElectronImage& image, double spill_fraction = kBloomSpillFraction);
// Reads the electron image out: CV_8UC1 for 8 bits, CV_16UC1 otherwise.
cv::Mat readOut(const ElectronImage& image, const SensorReadout& readout);

}  // namespace docksight::core::simulator
