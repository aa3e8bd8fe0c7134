#include "exposure_timeline.hpp"

#include <algorithm>
#include <cmath>

namespace docksight::plugins::aravis {

namespace {
// Intervals remembered: enough to cover a hiccup of the camera or the host, few enough that a
// frame-rate change is followed within a second at usual rates.
constexpr std::size_t kRememberedIntervals = 8;
// Before any frame and without a frame rate from the camera: a tenth of a second, slower than
// any camera the tracker keeps up with.
constexpr std::int64_t kUnknownIntervalNs = 100'000'000;
}  // namespace

void ExposureTimeline::reset(double exposure_us, std::int64_t nominal_interval_ns) {
  current_us_ = exposure_us;
  nominal_interval_ns_ = std::max<std::int64_t>(nominal_interval_ns, 0);
  changes_.clear();
  intervals_ns_.clear();
  last_received_ns_.reset();
}

std::int64_t ExposureTimeline::longestRecentIntervalNs() const {
  if (intervals_ns_.empty()) return nominal_interval_ns_ > 0 ? nominal_interval_ns_ : kUnknownIntervalNs;
  return *std::max_element(intervals_ns_.begin(), intervals_ns_.end());
}

void ExposureTimeline::noteChange(std::int64_t written_ns, double exposure_us) {
  const double before_us = latestUs();
  if (exposure_us == before_us) return;
  const auto exposing_ns = static_cast<std::int64_t>(std::ceil(std::max(before_us, 0.0) * 1e3));
  Change change{written_ns + longestRecentIntervalNs() + exposing_ns, exposure_us};
  // A later write never applies before an earlier one.
  if (!changes_.empty()) change.effective_ns = std::max(change.effective_ns, changes_.back().effective_ns);
  changes_.push_back(change);
}

double ExposureTimeline::exposureForFrame(std::int64_t received_ns) {
  if (last_received_ns_ && received_ns > *last_received_ns_) {
    intervals_ns_.push_back(received_ns - *last_received_ns_);
    if (intervals_ns_.size() > kRememberedIntervals) intervals_ns_.pop_front();
  }
  if (!last_received_ns_ || received_ns > *last_received_ns_) last_received_ns_ = received_ns;
  while (!changes_.empty() && received_ns >= changes_.front().effective_ns) {
    current_us_ = changes_.front().exposure_us;
    changes_.pop_front();
  }
  return current_us_;
}

}  // namespace docksight::plugins::aravis
