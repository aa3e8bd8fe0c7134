#include "docksight/tracking/track_associator.hpp"

#include <algorithm>
#include <cmath>

namespace docksight::core {

namespace {

bool usable(const Detection& detection) {
  return std::isfinite(detection.centroid_px.x) && std::isfinite(detection.centroid_px.y) &&
         std::isfinite(detection.certainty);
}

double distance(const cv::Point2d& a, const cv::Point2d& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// True when `pixel` is within `radius_px` of one of `expected_px` (null or empty: false).
bool nearExpected(const cv::Point2d& pixel, const std::vector<cv::Point2d>* expected_px, double radius_px) {
  if (expected_px == nullptr || radius_px <= 0.0) return false;
  return std::any_of(expected_px->begin(), expected_px->end(),
                     [&](const cv::Point2d& expected) { return distance(pixel, expected) <= radius_px; });
}

struct Candidate final {
  std::size_t track = 0;
  std::size_t detection = 0;
  double distance_px = 0.0;
  bool confirmed = false;
};

}  // namespace

double TrackedLed::hitFraction() const {
  return static_cast<double>(track.hits) / static_cast<double>(std::max(1, track.age_frames + 1));
}

cv::Point2d TrackAssociator::predict(const TrackedLed& led, double time_s, bool hold_motion) const {
  if (hold_motion) return led.last_measured_px;
  const double elapsed_s = std::max(0.0, time_s - led.last_hit_s);
  return led.last_measured_px + led.track.velocity_px_s * elapsed_s;
}

std::size_t TrackAssociator::confirmedCount() const {
  return static_cast<std::size_t>(
      std::count_if(tracks_.begin(), tracks_.end(), [](const TrackedLed& led) { return led.track.confirmed; }));
}

void TrackAssociator::clear() {
  tracks_.clear();
  // Ids stay unique within a run: next_id_ is not rewound.
}

void TrackAssociator::update(const AssociationStep& step) {
  static const std::vector<Detection> kNone;
  const std::vector<Detection>& detections = step.detections != nullptr ? *step.detections : kNone;
  const double now_s = step.frame_time_s;
  // The certainty a detection needs, relaxed where the pose predicts an LED.
  const auto required = [&](const Detection& detection, double threshold) {
    return nearExpected(detection.centroid_px, step.expected_px, step.expected_radius_px)
               ? std::min(threshold, step.expected_min_certainty)
               : threshold;
  };

  // Gate every (track, detection) pair.
  std::vector<cv::Point2d> predictions;
  predictions.reserve(tracks_.size());
  for (const auto& led : tracks_) predictions.push_back(predict(led, now_s, step.hold_motion));
  std::vector<Candidate> candidates;
  for (std::size_t d = 0; d < detections.size(); ++d) {
    const Detection& detection = detections[d];
    if (!usable(detection) || detection.certainty < required(detection, step.continue_min_certainty)) continue;
    for (std::size_t t = 0; t < tracks_.size(); ++t) {
      const double innovation_px = distance(detection.centroid_px, predictions[t]);
      if (innovation_px > step.gate_px) continue;
      // A jump too far too fast: the image speed implied since the last hit.
      const double elapsed_s = now_s - tracks_[t].last_hit_s;
      if (elapsed_s > 0.0 && !step.hold_motion) {
        const double speed_px_s = distance(detection.centroid_px, tracks_[t].last_measured_px) / elapsed_s;
        if (speed_px_s > step.max_speed_px_s) continue;
      }
      candidates.push_back({t, d, innovation_px, tracks_[t].track.confirmed});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.confirmed != b.confirmed) return a.confirmed;
    return a.distance_px < b.distance_px;
  });

  std::vector<int> detection_of_track(tracks_.size(), -1);
  std::vector<bool> detection_used(detections.size(), false);
  for (const auto& candidate : candidates) {
    if (detection_of_track[candidate.track] >= 0 || detection_used[candidate.detection]) continue;
    detection_of_track[candidate.track] = static_cast<int>(candidate.detection);
    detection_used[candidate.detection] = true;
  }

  // Update the existing tracks.
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    TrackedLed& led = tracks_[t];
    Track& track = led.track;
    ++track.age_frames;
    const int d = detection_of_track[t];
    if (d < 0) {
      ++track.consecutive_misses;
      track.detection_index = -1;
      track.position_px = predictions[t];
      continue;
    }
    const Detection& detection = detections[static_cast<std::size_t>(d)];
    const double elapsed_s = now_s - led.last_hit_s;
    if (elapsed_s > 0.0) {
      const cv::Point2d observed = (detection.centroid_px - led.last_measured_px) / elapsed_s;
      const double gain = track.hits <= 1 ? 1.0 : std::clamp(settings_.velocity_gain, 0.0, 1.0);
      track.velocity_px_s = track.velocity_px_s + (observed - track.velocity_px_s) * gain;
    }
    if (track.consecutive_misses > 0) led.streak_start_s = now_s;
    track.consecutive_misses = 0;
    ++track.hits;
    track.detection_index = d;
    track.position_px = detection.centroid_px;
    track.last_detection = detection;
    led.last_measured_px = detection.centroid_px;
    led.last_hit_s = now_s;
  }

  // Drop the stale.
  std::erase_if(tracks_, [&](const TrackedLed& led) {
    const double missed_s = now_s - led.last_hit_s;
    if (led.track.confirmed) return !step.keep_confirmed && missed_s > settings_.confirmed_coast_s;
    return missed_s > settings_.tentative_coast_s;
  });

  // Start tentative tracks from what is left, best first.
  if (!step.allow_new_tracks) return;
  for (std::size_t d = 0; d < detections.size() && tracks_.size() < settings_.max_tracks; ++d) {
    const Detection& detection = detections[d];
    if (detection_used[d] || !usable(detection) || detection.certainty < required(detection, step.new_track_min_certainty))
      continue;
    TrackedLed led;
    led.track.id = next_id_++;
    led.track.position_px = detection.centroid_px;
    led.track.first_seen_s = now_s;
    led.track.hits = 1;
    led.track.detection_index = static_cast<int>(d);
    led.track.last_detection = detection;
    led.first_position_px = detection.centroid_px;
    led.last_measured_px = detection.centroid_px;
    led.last_hit_s = now_s;
    led.streak_start_s = now_s;
    tracks_.push_back(std::move(led));
  }
}

}  // namespace docksight::core
