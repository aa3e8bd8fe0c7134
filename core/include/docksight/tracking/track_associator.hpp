#pragma once
// Detections to tracks: each track's position is predicted (constant image velocity), a
// detection may join a track only inside the gates (distance to the prediction in px, and the
// image speed the jump implies in px/s), assignment is greedy nearest-first with confirmed
// tracks served before tentative ones, and detections left over start tentative tracks.
// Confirmation (which tentative track becomes a reported LED) is the tracker's decision.
#include <cstddef>
#include <vector>

#include <opencv2/core/types.hpp>

#include "docksight/detection.hpp"
#include "docksight/track.hpp"

namespace docksight::core {

// A track with what the association needs beyond the public Track.
struct TrackedLed final {
  Track track;
  cv::Point2d first_position_px;     // where the first hit was
  cv::Point2d last_measured_px;      // the last hit's centroid
  double last_hit_s = 0.0;           // frame time of the last hit
  double streak_start_s = 0.0;       // frame time the current run of consecutive hits began

  double hitFraction() const;        // hits / frames since creation (including the first)
  double persistedS(double now_s) const { return now_s - track.first_seen_s; }
};

// Filled from the tracker's parameters (tracker_settings.cpp declares each one and its default).
struct AssociationSettings final {
  double velocity_gain{};      // weight of a new velocity observation, 0..1
  double confirmed_coast_s{};  // a confirmed track missed for longer is dropped
  double tentative_coast_s{};  // a tentative track missed for longer is dropped
  std::size_t max_tracks{};    // bound on tracks (confirmed + tentative)
};

// One frame's association, with the gates the tracker's state asks for.
struct AssociationStep final {
  double frame_time_s = 0.0;
  const std::vector<Detection>* detections = nullptr;  // best first
  double gate_px = 25.0;
  double max_speed_px_s = 300.0;
  double continue_min_certainty = 0.0;  // a detection this certain may continue a track
  double new_track_min_certainty = 0.0; // and this certain may start one
  bool allow_new_tracks = true;
  bool hold_motion = false;             // predict no motion (Lost: wait where they were)
  bool keep_confirmed = false;          // never drop confirmed tracks for misses (Lost)
  // Active search: where the last pose puts the model's LEDs in this frame. A detection within
  // expected_radius_px of one needs only expected_min_certainty to continue or start a track,
  // so that a dim LED the pose says is there is not judged by the brightest LED's level.
  const std::vector<cv::Point2d>* expected_px = nullptr;
  double expected_radius_px = 0.0;
  double expected_min_certainty = 0.0;
};

class TrackAssociator final {
 public:
  explicit TrackAssociator(AssociationSettings settings) : settings_(settings) {}

  void setSettings(const AssociationSettings& settings) { settings_ = settings; }
  const AssociationSettings& settings() const { return settings_; }

  // Predicts, gates, assigns, updates hits/misses/velocities, drops stale tracks and starts
  // tentative ones. Detections with a non-finite centroid or certainty are ignored.
  void update(const AssociationStep& step);
  // Where the track is expected at `time_s` (its last hit's position plus velocity x elapsed).
  cv::Point2d predict(const TrackedLed& led, double time_s, bool hold_motion = false) const;

  const std::vector<TrackedLed>& tracks() const { return tracks_; }
  std::vector<TrackedLed>& tracks() { return tracks_; }
  std::size_t confirmedCount() const;
  void clear();

 private:
  AssociationSettings settings_;
  std::vector<TrackedLed> tracks_;
  int next_id_ = 1;
};

}  // namespace docksight::core
