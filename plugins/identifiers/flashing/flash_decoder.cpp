#include "flash_decoder.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>

namespace docksight::plugins::flashing {

namespace {

// Intervals kept for the nominal frame interval (their median): enough to outvote a dropped
// frame or two, few enough to follow a frame-rate change within a second or so.
constexpr std::size_t kIntervalsKept = 9;
// A frame closer than this share of the nominal interval to the previous one is the same frame
// delivered twice.
constexpr double kDuplicateShare = 0.5;

// Frames either side of a bright/dim frame whose levels judge it.
constexpr std::size_t kLocalFrames = 4;

// The split of `levels` (log fluxes) into a dim and a bright class of least spread within each;
// empty when the classes' means are less than `min_log_contrast` apart (one level and its noise).
std::optional<double> twoLevelSplit(std::vector<double>& levels, double min_log_contrast) {
  std::sort(levels.begin(), levels.end());
  const std::size_t n = levels.size();
  double total = 0.0;
  double total_sq = 0.0;
  for (double v : levels) {
    total += v;
    total_sq += v * v;
  }
  std::optional<double> split;
  double best_spread = std::numeric_limits<double>::infinity();
  double low_sum = 0.0;
  double low_sq = 0.0;
  for (std::size_t k = 1; k < n; ++k) {
    low_sum += levels[k - 1];
    low_sq += levels[k - 1] * levels[k - 1];
    const double low_n = static_cast<double>(k);
    const double high_n = static_cast<double>(n - k);
    const double low_mean = low_sum / low_n;
    const double high_mean = (total - low_sum) / high_n;
    const double spread = (low_sq - low_n * low_mean * low_mean) + (total_sq - low_sq - high_n * high_mean * high_mean);
    if (spread < best_spread) {
      best_spread = spread;
      split = high_mean - low_mean >= min_log_contrast ? std::optional<double>(0.5 * (levels[k - 1] + levels[k]))
                                                       : std::nullopt;
    }
  }
  return split;
}

double median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace

std::size_t FlashDecoder::windowFor(const core::CodeSet& codes) {
  const std::size_t length = codes.codes.empty() ? 0 : codes.codes.front().size();
  return codes.frames_to_lock_with_erasure.value_or(2 * length);
}

core::Status FlashDecoder::configure(const std::vector<std::string>& codes, const FlashDecoderSettings& settings) {
  if (codes == codes_ && settings == settings_ && window_ > 0) return core::Status::ok();
  auto described = core::describeCodeSet(codes);
  if (!described) return core::Status::error("flash codes: " + described.error());
  const std::size_t length = codes.front().size();
  std::size_t window = settings.window_frames > 0 ? static_cast<std::size_t>(settings.window_frames)
                                                  : windowFor(described.value());
  if (window < length)
    return core::Status::error("window_frames " + std::to_string(window) + " is shorter than the codes' period of " +
                               std::to_string(length) + " frames");
  if (window > kMaxWindowFrames)
    return core::Status::error("the codes need a window of " + std::to_string(window) + " frames, more than the " +
                               std::to_string(kMaxWindowFrames) + " decoded");
  codes_ = codes;
  settings_ = settings;
  window_ = window;
  expected_.assign(codes.size(), std::vector<std::uint64_t>(length, 0));
  for (std::size_t led = 0; led < codes.size(); ++led)
    for (std::size_t phase = 0; phase < length; ++phase)
      for (std::size_t back = 0; back < window; ++back)
        if (codes[led][(phase + length - back % length) % length] == '1') expected_[led][phase] |= std::uint64_t{1} << back;
  reset();
  return core::Status::ok();
}

void FlashDecoder::reset() {
  histories_.clear();
  last_frame_s_.reset();
  recent_intervals_s_.clear();
}

void FlashDecoder::push(History& history, FlashSample sample) const {
  if (history.samples.size() >= window_) history.samples.erase(history.samples.begin());
  history.samples.push_back(sample);
}

void FlashDecoder::observe(double frame_time_s, double exposure_us, const std::vector<core::Track>& tracks,
                           const std::vector<core::Detection>& detections) {
  if (window_ == 0) return;
  // Which frame of the code this is: the next one, a later one (frames were dropped on the
  // way), or this one again.
  std::size_t dropped = 0;
  if (last_frame_s_) {
    const double interval_s = frame_time_s - *last_frame_s_;
    bool restarted = false;
    if (!recent_intervals_s_.empty()) {
      const double nominal_s = median(recent_intervals_s_);
      if (interval_s < kDuplicateShare * nominal_s) return;
      const double frames = std::round(interval_s / nominal_s);
      if (frames - 1.0 > settings_.max_gap_frames) {
        reset();
        restarted = true;
      } else if (frames > 1.0) {
        dropped = static_cast<std::size_t>(frames) - 1;
      }
    }
    // The raw interval: a dropped frame is outvoted, a new frame rate takes over.
    if (!restarted && interval_s > 0.0) recent_intervals_s_.push_back(interval_s);
    if (recent_intervals_s_.size() > kIntervalsKept) recent_intervals_s_.erase(recent_intervals_s_.begin());
  }
  last_frame_s_ = frame_time_s;

  std::vector<History> next;
  next.reserve(tracks.size());
  for (const core::Track& track : tracks) {
    // The track's history moves on to this frame (histories_ is replaced below).
    History history;
    const auto known = std::find_if(histories_.begin(), histories_.end(),
                                    [&](const History& h) { return h.track_id == track.id; });
    if (known != histories_.end()) history = std::move(*known);
    history.track_id = track.id;
    for (std::size_t k = 0; k < dropped && !history.samples.empty(); ++k) push(history, FlashSample{});
    FlashSample sample;
    sample.state = FlashSample::State::Missed;
    if (track.detection_index >= 0 && static_cast<std::size_t>(track.detection_index) < detections.size()) {
      const core::Detection& detection = detections[static_cast<std::size_t>(track.detection_index)];
      // A saturated core in a glow is detected as the core alone: the glow's disc is the light's
      // extent (a bright frame's core may be smaller than a dim frame's whole blob).
      const double extent_px = std::max(detection.area_px, std::numbers::pi * detection.halo_radius_px * detection.halo_radius_px);
      const double flux = detection.mean_intensity * extent_px / std::max(exposure_us, 1e-3);
      sample.state = FlashSample::State::Seen;
      sample.log_flux = flux > 0.0 ? std::log(flux) : -std::numeric_limits<double>::infinity();
    }
    // A track's history starts at its first sighting: the frames before it say nothing.
    if (sample.state == FlashSample::State::Seen || !history.samples.empty()) push(history, sample);
    name(history);
    next.push_back(std::move(history));
  }
  histories_ = std::move(next);
}

const FlashDecoder::History* FlashDecoder::historyOf(int track_id) const {
  for (const History& history : histories_)
    if (history.track_id == track_id) return &history;
  return nullptr;
}

std::vector<int> FlashDecoder::bits(int track_id) const {
  const History* history = historyOf(track_id);
  if (!history) return {};
  return bitsOf(*history);
}

std::vector<int> FlashDecoder::bitsOf(const History& history) const {
  // Bright/dim: a seen frame's bit is its level among the seen frames around it (a few frames
  // either side, so that an exposure change or a new threshold stage, which move every level
  // at once, do not read as a run of bits), or among the whole window's when the frames around
  // it show one level only (a run of lit bits).
  const std::size_t n = history.samples.size();
  const double min_log_contrast = std::log(settings_.min_contrast);
  const auto splitOf = [&](std::size_t from, std::size_t to) {
    scratch_levels_.clear();
    for (std::size_t k = from; k < to; ++k) {
      const FlashSample& sample = history.samples[k];
      if (sample.state == FlashSample::State::Seen && std::isfinite(sample.log_flux))
        scratch_levels_.push_back(sample.log_flux);
    }
    return twoLevelSplit(scratch_levels_, min_log_contrast);
  };
  const std::optional<double> window_split = splitOf(0, n);
  std::vector<int> bits;
  bits.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const FlashSample& sample = history.samples[k];
    switch (sample.state) {
      case FlashSample::State::Unknown: bits.push_back(-1); break;
      case FlashSample::State::Missed: bits.push_back(0); break;
      case FlashSample::State::Seen: {
        std::optional<double> split = splitOf(k >= kLocalFrames ? k - kLocalFrames : 0, std::min(n, k + kLocalFrames + 1));
        if (!split) split = window_split;
        bits.push_back(!split || !(sample.log_flux < *split) ? 1 : 0);
        break;
      }
    }
  }
  return bits;
}

std::optional<core::CodeMatch> FlashDecoder::decode(int track_id) const {
  const History* history = historyOf(track_id);
  if (!history) return std::nullopt;
  return history->decoded;
}

void FlashDecoder::name(History& history) const {
  history.decoded.reset();
  const std::optional<core::CodeMatch> found = match(history);
  if (!found || found->ambiguous) {
    if (found) history.decoded = found;
    return;
  }
  if (!history.named_led || *history.named_led == found->led) {
    history.named_led = found->led;
    history.rival_led.reset();
    history.rival_frames = 0;
    history.decoded = found;
    return;
  }
  // Another LED than the one named: believed after a whole window of it.
  history.rival_frames = history.rival_led == found->led ? history.rival_frames + 1 : 1;
  history.rival_led = found->led;
  if (history.rival_frames < window_) return;
  history.named_led = found->led;
  history.rival_led.reset();
  history.rival_frames = 0;
  history.decoded = found;
}

std::optional<core::CodeMatch> FlashDecoder::match(const History& history) const {
  if (history.samples.size() < window_) return std::nullopt;
  scratch_bits_ = bitsOf(history);
  std::uint64_t known = 0;
  std::uint64_t lit = 0;
  for (std::size_t back = 0; back < scratch_bits_.size(); ++back) {
    const int bit = scratch_bits_[scratch_bits_.size() - 1 - back];
    if (bit < 0) continue;
    known |= std::uint64_t{1} << back;
    if (bit == 1) lit |= std::uint64_t{1} << back;
  }
  const std::size_t length = codes_.front().size();
  // The window is chosen so that one unknown frame still leaves every code and phase apart.
  if (static_cast<std::size_t>(std::popcount(known)) + 1 < window_) return std::nullopt;
  // The best (code, phase), and the best of every other code.
  core::CodeMatch best;
  std::size_t best_distance = kMaxWindowFrames + 1;
  std::size_t runner_up = kMaxWindowFrames + 1;
  for (std::size_t led = 0; led < expected_.size(); ++led) {
    std::size_t led_distance = kMaxWindowFrames + 1;
    std::size_t led_phase = 0;
    for (std::size_t phase = 0; phase < length; ++phase) {
      const auto distance = static_cast<std::size_t>(std::popcount((lit ^ expected_[led][phase]) & known));
      if (distance < led_distance) {
        led_distance = distance;
        led_phase = phase;
      }
    }
    if (led_distance < best_distance) {
      runner_up = best_distance;
      best_distance = led_distance;
      best = core::CodeMatch{led, led_phase, led_distance, false};
    } else if (led_distance < runner_up) {
      runner_up = led_distance;
    }
  }
  if (best_distance > static_cast<std::size_t>(std::max(settings_.max_bit_errors, 0))) return std::nullopt;
  best.ambiguous = runner_up < best_distance + static_cast<std::size_t>(std::max(settings_.min_margin_bits, 1));
  return best;
}

}  // namespace docksight::plugins::flashing
