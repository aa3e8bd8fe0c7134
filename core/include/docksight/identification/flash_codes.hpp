#pragma once
// Flash codes: the mathematics a flashing LED identifier needs. Each LED repeats a code of L
// bits, one per camera frame ('1' lit); a track's recent on/off history names the LED and the
// code bit it is at (its phase), which the tracker does not know in advance. A code set is good
// when every (code, phase) looks unlike every other, so that missed or misread frames still
// name the right LED and phase.
//
// Codes are std::string of '0' and '1'; bit k of a code is shown in frames k, k + L, k + 2L ...
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "docksight/status.hpp"

namespace docksight::core {

// The longest code designCodeSet accepts: the search runs over every necklace of L bits.
inline constexpr std::size_t kMaxFlashCodeBits = 24;
// The most LEDs it designs for: a vehicle or a dock carries a handful, and the search and the
// figures grow with the square of the count.
inline constexpr std::size_t kMaxFlashCodeLeds = 64;

// The smallest Hamming distance between `a` and any cyclic shift of `b` (0 when b is a shift of
// a): how unlike each other two LEDs look whatever their phases. Both codes must be non-empty,
// of '0'/'1' only and of equal length.
Result<std::size_t> cyclicDistance(const std::string& a, const std::string& b);

// True when no shift other than the whole length maps `code` onto itself, so that a window of
// one period fixes the phase ("0101" is periodic: its phases 0 and 2 look the same). An empty
// code has no phase and is not aperiodic.
bool isAperiodic(const std::string& code);

struct CodeSetOptions final {
  std::size_t leds = 0;
  std::size_t bits = 0;
  // A flashing LED must be lit in at least this fraction of frames and never dark for more
  // than max_off_run frames in a row (counted around the repeat), or the tracker loses it.
  double min_on_fraction = 0.5;
  std::size_t max_off_run = 2;
};

struct CodeSet final {
  std::vector<std::string> codes;
  // Smallest Hamming distance between a (code, phase) and a (code, phase) of another LED.
  std::size_t min_distance = 0;
  // Smallest Hamming distance between a code and one of its own nontrivial shifts: how well
  // one period fixes the phase.
  std::size_t min_self_distance = 0;
  // One full period names LED and phase.
  std::size_t frames_to_lock = 0;
  // Misread bits in one period that a nearest-code decoder still corrects.
  std::size_t correctable_errors = 0;
  // The shortest window (>= one period) in which every (code, phase) still differs from every
  // other after any one of its frames is missed; empty when none up to 3 periods does.
  std::optional<std::size_t> frames_to_lock_with_erasure;
  // False when the search budget ran out before the set was shown to be the best possible.
  bool proven_optimal = false;
};

// A set of `leds` codes of `bits` bits: each aperiodic and within the on/off limits, no two the
// same under any shift, chosen to maximise min_distance and, among sets with the best
// min_distance, min_self_distance. Deterministic: the same options always give the same set.
// The search is exact over necklaces (one code per rotation class) and bounded by a fixed
// amount of work; when the bound is reached the best set found is returned with
// proven_optimal false. Refuses bits outside 2..kMaxFlashCodeBits, LEDs outside
// 2..kMaxFlashCodeLeds, and more LEDs than there are admissible necklaces.
Result<CodeSet> designCodeSet(const CodeSetOptions& options);

// The figures of CodeSet for a given set of codes (equal lengths, '0'/'1', at least two).
// proven_optimal is false: nothing was searched.
Result<CodeSet> describeCodeSet(const std::vector<std::string>& codes);

// The smallest window of w >= L frames in which any two different (code, phase) pairs differ in
// at least two frames, so that one missed frame leaves them apart; empty when no w up to 3L
// does (a periodic code, or two codes that are shifts of each other). Codes as describeCodeSet.
Result<std::optional<std::size_t>> framesToLockWithErasure(const std::vector<std::string>& codes);

struct CodeMatch final {
  std::size_t led = 0;       // index into the codes
  std::size_t phase = 0;     // the code bit shown in the newest frame of the window
  std::size_t distance = 0;  // known frames of the window that disagree with that code and phase
  bool ambiguous = false;    // another LED's code fits the window as well
};

// The (code, phase) agreeing best with `observed`, a track's on/off history oldest first, newest
// last: 1 lit, 0 dark, -1 unknown (missed, not seen). Unknown frames are ignored. Empty when the
// window holds fewer known frames than one period, or when no code is within max_distance.
// Among equally close fits the lowest LED index, then the lowest phase, is reported; ambiguous
// when an equally close fit names a different LED. Errors for malformed codes or observations.
Result<std::optional<CodeMatch>> matchCode(const std::vector<int>& observed, const std::vector<std::string>& codes,
                                           std::size_t max_distance);

}  // namespace docksight::core
