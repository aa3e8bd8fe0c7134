#pragma once
// The report's tracker (ALGORITHMS section 5): four states, association of detections to
// tracks, exposure control and the stage schedule. Every duration is in seconds of frame
// time, so a replay behaves exactly like the live run.
//
// - Initializing: the exposure starts long and is shortened while any detection at least
//   init_min_certainty is seen; once none is seen for init_hold_s at a held exposure, Acquiring.
//   (At the minimum exposure, or when the source cannot change exposure, the hold runs anyway.)
// - Acquiring: exposure held, minimum certainty lowered (acquiring_min_certainty); a candidate
//   seen in at least min_hit_fraction of frames for persistence_s, within acquire_drift_px of
//   where it appeared, is confirmed; acquire_min_tracks confirmed tracks: Tracking.
// - Model-vouched acquisition (Acquiring, when the caller gives fit_model):
//   tentative tracks seen for model_fit_persistence_s are handed to fit_model (identification
//   and the solver); when at least model_fit_min_leds of them are identified as the UUV model
//   with an unambiguous pose of reprojection RMS at most model_fit_max_rms_px, they are
//   confirmed at once and the tracker goes to Tracking. Clutter and a passing fish do not fit
//   a rigid layout of four or more LEDs, so the geometry does what the long wait does without it.
//   Not in Initializing: Tracking begun mid-descent starts at an exposure several times too long
//   for the exposure controller to recover (measured: lost tracks, wrong three-LED poses).
// - Tracking: confirmed tracks are reported; new tracks need min_certainty, persistence and
//   motion consistent with the tracked LEDs (a distractor crossing the image is not), up to the
//   UUV model's LED count; jumps outside the gates are rejected; exposure control runs on the
//   largest tracked blob. No confirmed track seen for lost_after_s: Lost. While fewer than
//   three confirmed tracks are seen (no pose, homing at most), the model-vouched fit also runs
//   on the tentative tracks; when they fit the model they are confirmed and the followed tracks
//   outside the fit are released (a stray lamp homed on before the UUV was resolved).
//   Active search: within search_radius_px of where the last pose puts a model LED, a
//   detection needs only search_min_certainty, a new track there is reported after
//   search_persistence_s (the pose, not the group's motion, vouches for it), and the detectors
//   are given a window there.
// - Lost: the exposure rises gradually (within the source's limits and lost_max_exposure_factor);
//   the last positions wait with a growing gate; confirmed tracks seen again for reacquire_s (or
//   new ones confirmed as in Acquiring): Tracking; lost_timeout_s: Initializing.
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "docksight/detection.hpp"
#include "docksight/parameters.hpp"
#include "docksight/status.hpp"
#include "docksight/track.hpp"
#include "docksight/tracker_state.hpp"
#include "docksight/tracking/exposure_controller.hpp"
#include "docksight/tracking/stage_schedule.hpp"
#include "docksight/tracking/track_associator.hpp"
#include "docksight/tracking/tracker_settings.hpp"

namespace docksight::core {

// What fit_model found for the detections it was given: those identified as model LEDs and the
// pose's quality. No pose: detection_indices empty.
struct ModelFit final {
  std::vector<std::size_t> detection_indices;
  double reprojection_rms_px = 0.0;
  double range_m = 0.0;
  bool ambiguous = false;
};

struct TrackerInput final {
  double frame_time_s = 0.0;                          // frame time, not wall time
  const std::vector<Detection>* detections = nullptr; // fused, best first, this frame
  double applied_exposure_us = 0.0;                   // what the source applied to this frame
  bool exposure_known = true;                         // false: applied_exposure_us means nothing
  double exposure_min_us = 1.0, exposure_max_us = 1e6;
  bool exposure_control = true;                       // false: a recording; commands are advisory
  std::optional<double> range_m;                      // latest pose range, when known
  std::size_t led_count = 5;                          // LEDs on the UUV model
  cv::Size image_size_px{};                           // clips the regions of interest; 0: unknown
  // The camera's focal length over the reference camera's (sceneScale): the settings' pixel
  // sizes and the schedule's separation_px are the reference camera's (scaledToScene).
  double scene_scale = 1.0;
  // Active search: where the last pose puts the model's LEDs in this frame (those the pose
  // says are clearly visible); empty when there is no recent pose. Used in Tracking only.
  std::vector<cv::Point2d> expected_led_px;
  // Model-vouched acquisition: identifies and solves the given detections (indices into
  // `detections`) as the UUV model. Unset: that rule is off.
  std::function<ModelFit(const std::vector<std::size_t>&)> fit_model;
};

struct TrackerOutput final {
  TrackerState state = TrackerState::Initializing;
  // Confirmed tracks seen this frame (the reported LEDs); Track::detection_index points into
  // the input detections.
  std::vector<Track> tracks;
  // Everything else for display: tentative tracks, and confirmed ones missed this frame or
  // waiting in Lost (Track::confirmed tells them apart; detection_index -1 when missed).
  std::vector<Track> tentative_tracks;
  std::vector<cv::Rect> regions_of_interest;          // for the NEXT frame; empty = full frame
  std::optional<double> exposure_command_us;          // for the next frame, when it changes
  double blob_area_px = 0.0;                          // largest tracked blob (controller input)
  double min_certainty = 0.0;                         // in force this frame (for new tracks)
  std::vector<std::string> events;                    // transitions with reasons, this frame
  // Parameter overrides by owner (a detector, "fusion", ...) and name, from the
  // stage schedule, to apply before the next frame. An owner appears only on the frames its
  // overrides change (and on the first frame); its set then replaces that owner's previous
  // overrides in full (an empty set: back to the configured values). The tracker applies its
  // own ("tracker") overrides itself; they never appear here.
  std::map<std::string, ParameterSet> scheduled_parameters;
};

class Tracker final {
 public:
  Tracker();
  ~Tracker();
  Tracker(Tracker&&) noexcept;
  Tracker& operator=(Tracker&&) noexcept;

  static ParameterSchema schema();                    // owner "tracker" in the config
  // Validated values, live; names not given keep their current values. All or nothing.
  Status setParameters(const ParameterSet& parameters);
  // Checks the structure and the "tracker" overrides (other owners are the pipeline's to check,
  // e.g. with typedScheduleFor). Starts with no schedule; an empty schedule turns scheduling
  // off.
  Status setSchedule(StageSchedule schedule);
  TrackerOutput update(const TrackerInput& input);
  void reset();                                       // back to Initializing
  TrackerState state() const { return state_; }

  // In force: base + schedule, scaled to the camera of the last update (scaledToScene).
  const TrackerSettings& settings() const { return settings_; }
  const StageSchedule& schedule() const { return schedule_; }
  const ExposureController& exposureController() const { return *controller_; }

 private:
  struct Step;  // one update's working values

  void handleInitializing(Step& step);
  void handleAcquiring(Step& step);
  void handleTracking(Step& step);
  void handleLost(Step& step);
  void associate(Step& step);
  // Initializing: true while enough LED-like tracks to fit the layout are forming at this
  // exposure (they stay put, not yet model_fit_persistence_s old): shortening now would dim the
  // fin LEDs away before the fit could try them. Once per exposure, for that long at most.
  bool waitForLayout(const Step& step);
  // Initializing: removes from `candidate_px` the candidates back where a shortening shed a
  // light (brightening: an approaching UUV's LED, not ambient light) and returns how many.
  std::size_t setAsideReturningLights(const Step& step, std::vector<cv::Point2d>& candidate_px);
  // Initializing's search from the start: its start exposure, hold, layout wait and shed lights.
  void restartInitializingSearch();
  void confirmTracks(Step& step);
  // The persistence rule's "stays put": within acquire_drift_px + acquire_drift_speed_px_s x its
  // age of the spot it appeared at.
  bool staysPut(const TrackedLed& led, double now_s) const;
  // A track that did not stay put starts again from where it is; true then.
  bool restartIfMoved(TrackedLed& led, double now_s) const;
  // Model-vouched acquisition; true when it confirmed tracks and went to Tracking.
  bool confirmByModelFit(Step& step);
  bool consistentWithGroup(const TrackedLed& candidate) const;
  // True when `candidate` lies where the pose predicts an LED that no confirmed LED seen this
  // frame covers.
  bool atFreeExpectedPosition(const Step& step, const TrackedLed& candidate) const;
  std::size_t confirmedSeenFor(double now_s, double duration_s) const;
  void transition(Step& step, TrackerState next, const std::string& reason);
  void command(Step& step, double exposure_us);
  void runExposureController(Step& step);
  // True when more LED-like candidates than the UUV has LEDs are seen outside the tracked ones:
  // the exposure has reached the ambient light (daylit water, lit fish), which then sets a
  // ceiling below this exposure for the rest of the run (ambient_ceiling_us_).
  bool holdBelowAmbient(Step& step);
  void raiseExposureWhileLost(Step& step);
  void fillOutput(Step& step);
  void buildRegionsOfInterest(Step& step);
  void updateSchedule(Step& step);
  Status applySettings(const ParameterSet& base, const ParameterSet& tracker_overrides);
  std::optional<double> trackedSeparationPx() const;
  // The tracked LED the exposure controller watches (exposure_blob: the largest or smallest
  // blob, kept until another beats it by exposure_blob_switch_ratio); null when none is tracked.
  const TrackedLed* watchedBlob() const;
  void updateWatchedBlob();

  double scene_scale_ = 1.0;                // settings_ are scaled to it (TrackerInput::scene_scale)
  ParameterSet base_;                      // configured values (every name present)
  ParameterSet tracker_overrides_;         // from the schedule, in force
  StageSchedule schedule_;
  TrackerSettings settings_;
  std::unique_ptr<ExposureController> controller_;
  TrackAssociator associator_{AssociationSettings{}};  // given settings_.association before each use
  std::optional<int> watched_track_id_;

  TrackerState state_ = TrackerState::Initializing;
  double state_since_s_ = 0.0;
  std::optional<double> last_time_s_;
  double last_interval_s_ = 0.0;
  std::size_t frames_in_state_ = 0;

  bool init_started_ = false;
  std::optional<double> init_hold_since_s_;
  double init_started_s_ = 0.0;
  std::string init_hold_note_;               // why the hold runs, for the event
  std::optional<double> init_layout_wait_since_s_;  // Initializing waiting for a layout to persist
  // Lights a shortening shed (gone on its first settled frame): where and when last seen, and
  // whether one came back after long enough away to be a brightening light.
  struct ShedLight final {
    cv::Point2d position_px;
    double last_seen_s = 0.0;
    bool returned = false;
  };
  std::vector<ShedLight> init_shed_lights_;
  // The candidates the last shortening was for, until its first settled frame tells which it shed.
  std::vector<cv::Point2d> init_shortened_for_px_;

  std::optional<double> pending_command_us_;  // sent, not yet seen applied
  double command_time_s_ = 0.0;
  std::optional<double> last_command_us_;     // last value emitted

  std::optional<double> ambient_ceiling_us_;  // exposures at which the ambient light floods the image start here
  double ambient_clutter_certainty_ = 0.0;   // untracked candidates' summed certainty at the last cut
  double lost_start_exposure_us_ = 0.0;
  double lost_last_step_s_ = 0.0;
  double last_confirmed_hit_s_ = 0.0;

  std::optional<double> schedule_value_;      // last known separation or range
  std::map<std::string, ParameterSet> emitted_overrides_;
  bool schedule_emitted_ = false;
};

}  // namespace docksight::core
