#pragma once
// The flash-code decoder: per tracked blob, the recent frames' on/off and brightness history,
// and which LED's code (and which bit of it) that history shows.
//
// Each LED repeats its code one bit per camera frame. On/off keying shows a '0' as a frame in
// which the track is followed but not seen; bright/dim keying shows it as a dimmer blob, so
// the bit of a seen frame is read from the blob's flux (pixel sum per microsecond of exposure)
// against the track's own bright and dim levels over the window. Frame times tell a frame the
// camera dropped (a gap of about two intervals: the bit is unknown, the code moved on) from a
// frame delivered twice (about no time: ignored); a longer gap restarts every history.
//
// A track keeps the LED it was first named; when its window starts to show another LED's code
// (the tracker moved it onto another blob, or its history mixes two) it is left unnamed until a
// whole window of frames has shown the new code.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "docksight/detection.hpp"
#include "docksight/identification/flash_codes.hpp"
#include "docksight/track.hpp"

namespace docksight::plugins::flashing {

// The longest window decoded: a window is one 64-bit word per (code, phase).
inline constexpr std::size_t kMaxWindowFrames = 64;

struct FlashDecoderSettings final {
  int window_frames = 0;        // frames decoded per track (0: what the code set needs, below)
  int max_bit_errors = 1;       // misread frames tolerated in the window
  int min_margin_bits = 2;      // the next LED's code must disagree in this many more frames
  double min_contrast = 1.6;    // bright/dim: bright over dim flux for the levels to count
  int max_gap_frames = 3;       // dropped frames in a row bridged; more restart the histories
  bool operator==(const FlashDecoderSettings&) const = default;
};

// One frame of a track: seen (and its flux), followed but not seen, or unknown (dropped).
struct FlashSample final {
  enum class State : signed char { Unknown = -1, Missed = 0, Seen = 1 };
  State state = State::Unknown;
  double log_flux = 0.0;  // Seen only
};

class FlashDecoder final {
 public:
  // The window a code set needs: with one frame of it missed, every (code, phase) still
  // differs from every other (at least one period; two periods when no window up to three does).
  static std::size_t windowFor(const core::CodeSet& codes);

  // The codes decoded against (one per model LED, equal lengths) and the settings; histories
  // are kept when neither changes.
  core::Status configure(const std::vector<std::string>& codes, const FlashDecoderSettings& settings);

  // One frame: its time, the tracks followed in it and the frame's detections they point into.
  void observe(double frame_time_s, double exposure_us, const std::vector<core::Track>& tracks,
               const std::vector<core::Detection>& detections);

  // The LED (index into the codes) and phase track `track_id`'s window showed at the last
  // observed frame, once the window is full; empty while it fills, for an unknown track, when no
  // code is within max_bit_errors, and while the track changes LED (above). Ambiguous when
  // another LED's code is less than min_margin_bits further (an error or two more and it would
  // name the other LED).
  std::optional<core::CodeMatch> decode(int track_id) const;

  // The bits the window holds for `track_id`, oldest first (1 lit, 0 dark, -1 unknown), as
  // decode reads them; empty for an unknown track.
  std::vector<int> bits(int track_id) const;

  std::size_t window() const { return window_; }
  void reset();

 private:
  struct History final {
    int track_id = 0;
    std::vector<FlashSample> samples;  // oldest first, at most window_
    std::optional<std::size_t> named_led;   // the LED the track was named
    std::optional<std::size_t> rival_led;   // another LED its window now shows ...
    std::size_t rival_frames = 0;           // ... for this many frames in a row
    std::optional<core::CodeMatch> decoded; // at the last observed frame
  };
  const History* historyOf(int track_id) const;
  void push(History& history, FlashSample sample) const;
  std::vector<int> bitsOf(const History& history) const;
  std::optional<core::CodeMatch> match(const History& history) const;
  void name(History& history) const;

  std::vector<std::string> codes_;
  // Per code and phase the window's expected bits, newest frame in bit 0 ('1' set).
  std::vector<std::vector<std::uint64_t>> expected_;
  FlashDecoderSettings settings_;
  std::size_t window_ = 0;
  std::vector<History> histories_;
  std::optional<double> last_frame_s_;
  std::vector<double> recent_intervals_s_;  // the last few single-frame intervals, for the nominal one
  mutable std::vector<int> scratch_bits_;
  mutable std::vector<double> scratch_levels_;
};

}  // namespace docksight::plugins::flashing
