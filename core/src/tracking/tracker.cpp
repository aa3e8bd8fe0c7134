#include "docksight/tracking/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "docksight/parameter_owners.hpp"
#include "docksight/tracking/band_exposure_controller.hpp"
#include "docksight/tracking/report_exposure_controller.hpp"
#include "docksight/tracking/roi_builder.hpp"

namespace docksight::core {

namespace {

std::string fixed(double value, int decimals) {
  std::ostringstream stream;
  stream << std::fixed << std::setprecision(decimals) << value;
  return stream.str();
}

std::string exposureText(double exposure_us) { return fixed(exposure_us, exposure_us < 10.0 ? 2 : 0) + " us"; }
// The frame's exposure for an event: a video file's is unknown, not 0 us.
std::string appliedExposureText(const TrackerInput& input) {
  return input.exposure_known ? exposureText(input.applied_exposure_us) : std::string("an unknown exposure");
}

std::string plural(std::size_t count, const char* noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

double distance(const cv::Point2d& a, const cv::Point2d& b) { return std::hypot(a.x - b.x, a.y - b.y); }

bool usable(const Detection& detection) {
  return std::isfinite(detection.centroid_px.x) && std::isfinite(detection.centroid_px.y) &&
         std::isfinite(detection.certainty);
}

// The controller is rebuilt (and forgets what it learned) only when its own settings change.
bool sameController(const TrackerSettings& a, const TrackerSettings& b) {
  return a.exposure_controller == b.exposure_controller && a.report == b.report && a.band == b.band;
}

bool sameValues(const ParameterSet& a, const ParameterSet& b) { return a.values() == b.values(); }

}  // namespace

struct Tracker::Step {
  const TrackerInput& input;
  const std::vector<Detection>& detections;
  double now_s = 0.0;
  ExposureLimits limits;
  bool can_command = true;  // the applied exposure and the limits make sense
  bool settled = true;      // no command outstanding
  bool transitioned = false;
  TrackerOutput output;
};

Tracker::Tracker() {
  base_ = defaults(trackerSchema());
  (void)applySettings(base_, {});
}

Tracker::~Tracker() = default;
Tracker::Tracker(Tracker&&) noexcept = default;
Tracker& Tracker::operator=(Tracker&&) noexcept = default;

ParameterSchema Tracker::schema() { return trackerSchema(); }

Status Tracker::applySettings(const ParameterSet& base, const ParameterSet& tracker_overrides) {
  ParameterSet merged = base;
  merged.merge(tracker_overrides);
  auto settings = trackerSettingsFrom(merged);
  if (!settings) return settings.status();
  TrackerSettings scaled = scaledToScene(std::move(settings).value(), scene_scale_);
  const bool rebuild = !controller_ || !sameController(scaled, settings_);
  settings_ = std::move(scaled);
  tracker_overrides_ = tracker_overrides;
  if (rebuild) {
    if (settings_.exposure_controller == ExposureControllerKind::Band) {
      controller_ = std::make_unique<BandExposureController>(settings_.band);
    } else {
      controller_ = std::make_unique<ReportExposureController>(settings_.report);
    }
  }
  return Status::ok();
}

Status Tracker::setParameters(const ParameterSet& parameters) {
  auto checked = validate(trackerSchema(), parameters);
  if (!checked) return Status::error("tracker: " + checked.error());
  ParameterSet merged = base_;
  merged.merge(checked.value());
  if (Status status = applySettings(merged, tracker_overrides_); !status) return status;
  base_ = std::move(merged);
  return Status::ok();
}

Status Tracker::setSchedule(StageSchedule schedule) {
  if (const auto problem = schedule.validate()) return Status::error("schedule: " + *problem);
  const ParameterSchema schema = trackerSchema();
  for (std::size_t i = 0; i < schedule.stages.size(); ++i) {
    auto owner = schedule.stages[i].parameters.find(std::string(kTrackerOwner));
    if (owner == schedule.stages[i].parameters.end()) continue;
    ParameterSet converted;
    for (const auto& [name, value] : owner->second.values()) {
      const std::string field = "schedule: stages[" + std::to_string(i) + "].parameters.tracker." + name;
      const ParameterSpec* spec = findSpec(schema, name);
      if (spec == nullptr) return Status::error(field + ": the tracker has no such parameter");
      auto checked = validateValue(*spec, value);
      if (!checked) return Status::error(field + ": " + checked.error());
      converted.set(name, checked.value());
    }
    ParameterSet merged = base_;
    merged.merge(converted);
    if (auto settings = trackerSettingsFrom(merged); !settings) {
      return Status::error("schedule: stages[" + std::to_string(i) + "]: " + settings.error());
    }
    owner->second = std::move(converted);
  }
  if (schedule.by != schedule_.by) schedule_value_.reset();  // a separation is no range
  schedule_ = std::move(schedule);
  emitted_overrides_.clear();
  schedule_emitted_ = false;
  const auto overrides = schedule_value_ ? schedule_.evaluate(*schedule_value_) : schedule_.farthest();
  const auto tracker = overrides.find(std::string(kTrackerOwner));
  return applySettings(base_, tracker != overrides.end() ? tracker->second : ParameterSet{});
}

void Tracker::reset() {
  associator_.clear();
  watched_track_id_.reset();
  controller_->reset();
  state_ = TrackerState::Initializing;
  state_since_s_ = 0.0;
  last_time_s_.reset();
  last_interval_s_ = 0.0;
  frames_in_state_ = 0;
  restartInitializingSearch();
  init_hold_note_.clear();
  pending_command_us_.reset();
  command_time_s_ = 0.0;
  last_command_us_.reset();
  ambient_ceiling_us_.reset();
  ambient_clutter_certainty_ = 0.0;
  lost_start_exposure_us_ = 0.0;
  lost_last_step_s_ = 0.0;
  last_confirmed_hit_s_ = 0.0;
  schedule_value_.reset();
  emitted_overrides_.clear();
  schedule_emitted_ = false;
  const auto far = schedule_.farthest();
  const auto tracker = far.find(std::string(kTrackerOwner));
  (void)applySettings(base_, tracker != far.end() ? tracker->second : ParameterSet{});
}

TrackerOutput Tracker::update(const TrackerInput& input) {
  static const std::vector<Detection> kNone;
  const double now_s = input.frame_time_s;
  std::vector<std::string> early_events;
  if (!std::isfinite(now_s)) {
    TrackerOutput output;
    output.state = state_;
    output.events.push_back("frame time is not finite: frame ignored");
    return output;
  }
  if (last_time_s_ && now_s < *last_time_s_) {
    early_events.push_back("frame time went backwards (" + fixed(*last_time_s_, 3) + " s -> " + fixed(now_s, 3) +
                           " s): tracker reset");
    reset();
  }
  if (std::isfinite(input.scene_scale) && input.scene_scale > 0.0 && input.scene_scale != scene_scale_) {
    scene_scale_ = input.scene_scale;
    if (Status status = applySettings(base_, tracker_overrides_); !status) {
      early_events.push_back("camera scale " + fixed(scene_scale_, 3) + ": tracker settings kept: " + status.message());
    }
  }
  if (!last_time_s_) state_since_s_ = now_s;
  last_interval_s_ = last_time_s_ ? now_s - *last_time_s_ : 0.0;
  last_time_s_ = now_s;

  Step step{input, input.detections != nullptr ? *input.detections : kNone, now_s, {}, true, true, false, {}};
  step.output.events = std::move(early_events);
  step.limits = {input.exposure_min_us, input.exposure_max_us};
  const double applied = input.applied_exposure_us;
  if (!input.exposure_known) {
    // A video file or image folder never knows its exposure: no command can be built from it,
    // and saying so on every frame would drown the events that matter.
    step.can_command = false;
  } else if (!std::isfinite(applied) || applied <= 0.0) {
    step.can_command = false;
    step.output.events.push_back("applied exposure " + fixed(applied, 3) + " us is not usable: exposure held");
  } else if (!std::isfinite(input.exposure_min_us) || !std::isfinite(input.exposure_max_us) ||
             input.exposure_min_us <= 0.0 || input.exposure_max_us < input.exposure_min_us) {
    step.can_command = false;
    step.output.events.push_back("exposure limits [" + fixed(input.exposure_min_us, 3) + ", " +
                                 fixed(input.exposure_max_us, 3) + "] us are not usable: exposure held");
  }

  // Has the last command been applied (or is it no use waiting)?
  if (pending_command_us_) {
    const double ratio = step.can_command ? applied / *pending_command_us_ : 1.0;
    const double tolerance = 1.0 + settings_.exposure_settle_tolerance;
    if ((ratio <= tolerance && ratio >= 1.0 / tolerance) ||
        now_s - command_time_s_ >= settings_.exposure_settle_timeout_s) {
      pending_command_us_.reset();
    }
  }
  step.settled = !pending_command_us_.has_value();

  switch (state_) {
    case TrackerState::Initializing: handleInitializing(step); break;
    case TrackerState::Acquiring: handleAcquiring(step); break;
    case TrackerState::Tracking: handleTracking(step); break;
    case TrackerState::Lost: handleLost(step); break;
  }
  frames_in_state_ = step.transitioned ? 0 : frames_in_state_ + 1;

  fillOutput(step);
  buildRegionsOfInterest(step);
  updateSchedule(step);
  return std::move(step.output);
}

void Tracker::transition(Step& step, TrackerState next, const std::string& reason) {
  step.output.events.push_back(toString(state_) + " -> " + toString(next) + ": " + reason);
  state_ = next;
  state_since_s_ = step.now_s;
  step.transitioned = true;
  controller_->reset();
  switch (next) {
    case TrackerState::Initializing:
      associator_.clear();
      ambient_ceiling_us_.reset();
      restartInitializingSearch();
      schedule_value_.reset();
      break;
    case TrackerState::Acquiring:
      associator_.clear();
      break;
    case TrackerState::Tracking:
      last_confirmed_hit_s_ = step.now_s;
      break;
    case TrackerState::Lost:
      lost_start_exposure_us_ = step.input.applied_exposure_us;
      lost_last_step_s_ = step.now_s;
      break;
  }
}

void Tracker::restartInitializingSearch() {
  init_started_ = false;
  init_hold_since_s_.reset();
  init_layout_wait_since_s_.reset();
  init_shed_lights_.clear();
  init_shortened_for_px_.clear();
}

void Tracker::command(Step& step, double exposure_us) {
  // A recording cannot act on a command: report it, wait for nothing.
  if (step.input.exposure_control) {
    pending_command_us_ = exposure_us;
    command_time_s_ = step.now_s;
  }
  if (!last_command_us_ || std::abs(exposure_us - *last_command_us_) > 1e-9 * std::max(1.0, exposure_us)) {
    step.output.exposure_command_us = exposure_us;
  }
  last_command_us_ = exposure_us;
}

void Tracker::handleInitializing(Step& step) {
  const double applied = step.input.applied_exposure_us;
  if (!init_started_) {
    init_started_ = true;
    init_started_s_ = step.now_s;
    init_hold_since_s_.reset();
    if (step.can_command) {
      const double start_us = std::clamp(settings_.init_start_exposure_us, step.limits.min_us, step.limits.max_us);
      if (const auto start = limitedCommand(start_us, applied, step.limits)) {
        command(step, *start);
        if (step.input.exposure_control) return;  // this frame was taken at the old exposure
      }
    }
  }
  if (!step.settled) return;

  // The exposure search exists to reject ambient light and marine life; LED-like points that
  // fit the UUV's layout need no such rejection, so a UUV already in view is taken at once.
  associate(step);
  if (confirmByModelFit(step)) return;

  // A UUV already in view and closing keeps brightening: shortening would chase it for ever.
  // After init_timeout_s the exposure reached is held and acquisition starts anyway.
  if (settings_.init_timeout_s > 0.0 && step.now_s - init_started_s_ >= settings_.init_timeout_s) {
    transition(step, TrackerState::Acquiring,
               "candidates still seen after " + fixed(step.now_s - init_started_s_, 1) + " s of shortening; holding " +
                   appliedExposureText(step.input));
    return;
  }

  std::vector<cv::Point2d> candidate_px;
  for (const Detection& d : step.detections) {
    // A saturated blob is a candidate whatever its certainty: the exposure is too long for it
    // (a glow of merged LEDs far away has a low certainty but still needs shortening).
    const double saturated_px = d.saturated_fraction * d.area_px;
    if (usable(d) && (d.certainty >= settings_.init_min_certainty ||
                      (settings_.init_saturated_px > 0.0 && saturated_px >= settings_.init_saturated_px)))
      candidate_px.push_back(d.centroid_px);
  }
  const std::size_t returning = setAsideReturningLights(step, candidate_px);
  const std::size_t candidates = candidate_px.size();
  const std::optional<double> shorter =
      step.can_command ? limitedCommand(applied * settings_.init_exposure_step, applied, step.limits) : std::nullopt;
  if (candidates > 0 && shorter && waitForLayout(step)) return;
  if (candidates > 0 && shorter) {
    command(step, *shorter);
    // A recording applies no shortening, so none can shed anything.
    if (step.input.exposure_control) init_shortened_for_px_ = candidate_px;
    init_layout_wait_since_s_.reset();
    if (step.input.exposure_control) {
      init_hold_since_s_.reset();
      return;
    }
  }
  if (candidates > 0 && init_hold_since_s_ && init_hold_note_.rfind("no candidate", 0) == 0) {
    init_hold_since_s_.reset();  // a candidate came back and cannot be shortened away
  }
  if (!init_hold_since_s_) {
    init_hold_since_s_ = step.now_s;
    if (candidates == 0) {
      init_hold_note_ = "no candidate above certainty " + fixed(settings_.init_min_certainty, 2) + " and none saturated";
    } else if (!step.input.exposure_control) {
      init_hold_note_ = "exposure not controllable (recording), " + plural(candidates, "candidate") + " seen";
    } else {
      init_hold_note_ = plural(candidates, "candidate") + " remain at the shortest exposure";
    }
  }
  if (candidates == 0 && returning > 0 && init_hold_note_.find("brightening") == std::string::npos)
    init_hold_note_ += " but " + plural(returning, "brightening light") + " a shortening shed and not chased";
  const double held_s = step.now_s - *init_hold_since_s_;
  if (held_s >= settings_.init_hold_s) {
    transition(step, TrackerState::Acquiring,
               init_hold_note_ + " for " + fixed(held_s, 1) + " s at " + appliedExposureText(step.input));
  }
}

std::size_t Tracker::setAsideReturningLights(const Step& step, std::vector<cv::Point2d>& candidate_px) {
  // The candidates the last shortening was for and that its first settled frame no longer
  // shows were shed by it: ambient glow and lamps stay shed at shorter exposures.
  for (const cv::Point2d& p : init_shortened_for_px_) {
    const bool still_seen = std::any_of(candidate_px.begin(), candidate_px.end(), [&](const cv::Point2d& q) {
      return distance(p, q) <= settings_.acquire_drift_px;
    });
    if (!still_seen) init_shed_lights_.push_back({p, step.now_s, false});
  }
  init_shortened_for_px_.clear();
  // One that is back where a shortening shed it, after init_return_min_absence_s away,
  // brightens: an approaching UUV's LED. Shortening for it again would chase it for ever and
  // lose its dimmer neighbours; it does not count while it stays. One back sooner flickered at
  // the threshold: it was never shed, and counts. "Where" allows the drift of a UUV holding
  // station (the persistence rule's).
  std::size_t returning = 0;
  std::erase_if(candidate_px, [&](const cv::Point2d& q) {
    for (auto light = init_shed_lights_.begin(); light != init_shed_lights_.end(); ++light) {
      const double away_s = std::max(0.0, step.now_s - light->last_seen_s);
      if (distance(light->position_px, q) > settings_.acquire_drift_px + settings_.acquire_drift_speed_px_s * away_s)
        continue;
      if (!light->returned && !(settings_.init_return_min_absence_s > 0.0 && away_s >= settings_.init_return_min_absence_s)) {
        init_shed_lights_.erase(light);
        return false;
      }
      light->returned = true;
      light->position_px = q;  // followed as it drifts
      light->last_seen_s = step.now_s;
      ++returning;
      return true;
    }
    return false;
  });
  return returning;
}

bool Tracker::waitForLayout(const Step& step) {
  if (!step.input.fit_model || settings_.model_fit_min_leds == 0) return false;
  // Tracks that stay put and are seen this frame, not yet old enough for the fit.
  const auto forming = static_cast<std::size_t>(
      std::count_if(associator_.tracks().begin(), associator_.tracks().end(), [&](const TrackedLed& led) {
        return led.track.consecutive_misses == 0 && led.persistedS(step.now_s) < settings_.model_fit_persistence_s &&
               staysPut(led, step.now_s);
      }));
  // Enough for a layout, and not a flood of clutter (the ambient light at a long exposure: the
  // fit is offered at most the model's LEDs and two more, and shortening is what sheds it).
  const std::size_t seen = forming + associator_.confirmedCount();
  const bool layout_sized = seen >= settings_.model_fit_min_leds && seen <= step.input.led_count + 2;
  if (!layout_sized) {
    init_layout_wait_since_s_.reset();
    return false;
  }
  if (!init_layout_wait_since_s_) init_layout_wait_since_s_ = step.now_s;
  // Long enough for the fit to be tried once, with a frame to spare.
  return step.now_s - *init_layout_wait_since_s_ < settings_.model_fit_persistence_s + 2.0 * last_interval_s_;
}

void Tracker::associate(Step& step) {
  AssociationStep association;
  association.frame_time_s = step.now_s;
  association.detections = &step.detections;
  association.gate_px = settings_.gate_px;
  association.max_speed_px_s = settings_.max_speed_px_s;
  association.continue_min_certainty = settings_.acquiring_min_certainty;
  association.new_track_min_certainty = settings_.acquiring_min_certainty;
  if (state_ == TrackerState::Tracking) {
    // Hysteresis: the certainty that started a track keeps it; a new one needs the raised one.
    association.new_track_min_certainty = settings_.min_certainty;
    association.continue_min_certainty = std::min(settings_.min_certainty, settings_.acquiring_min_certainty);
    association.expected_px = &step.input.expected_led_px;
    association.expected_radius_px = settings_.search_radius_px;
    association.expected_min_certainty = settings_.search_min_certainty;
  } else if (state_ == TrackerState::Lost) {
    association.gate_px = settings_.gate_px + settings_.lost_gate_growth_px_s * (step.now_s - state_since_s_);
    association.hold_motion = true;
    association.keep_confirmed = true;
  }
  associator_.setSettings(settings_.association);
  associator_.update(association);
}

bool Tracker::consistentWithGroup(const TrackedLed& candidate) const {
  std::vector<const TrackedLed*> group;
  for (const auto& led : associator_.tracks()) {
    if (led.track.confirmed && led.track.consecutive_misses == 0) group.push_back(&led);
  }
  if (group.empty()) {
    for (const auto& led : associator_.tracks()) {
      if (led.track.confirmed) group.push_back(&led);
    }
  }
  if (group.empty()) return false;
  cv::Point2d centre{0.0, 0.0};
  cv::Point2d velocity{0.0, 0.0};
  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x, min_y = min_x, max_y = -min_x;
  for (const TrackedLed* led : group) {
    centre += led->track.position_px;
    velocity += led->track.velocity_px_s;
    min_x = std::min(min_x, led->track.position_px.x);
    max_x = std::max(max_x, led->track.position_px.x);
    min_y = std::min(min_y, led->track.position_px.y);
    max_y = std::max(max_y, led->track.position_px.y);
  }
  const double n = static_cast<double>(group.size());
  centre = centre / n;
  velocity = velocity / n;
  const double extent = std::max(max_x - min_x, max_y - min_y);
  const double margin = std::max(settings_.group_margin_px, settings_.group_margin_fraction * extent);
  const cv::Point2d p = candidate.last_measured_px;
  if (p.x < min_x - margin || p.x > max_x + margin || p.y < min_y - margin || p.y > max_y + margin) return false;
  // The UUV's LEDs move together: a translation plus a scale rate about their centre (the image
  // grows as the UUV closes). Fit the scale rate to the tracked LEDs, predict the candidate's
  // velocity from it, and accept only a small residual.
  double radial_sum = 0.0;
  double radius_sum = 0.0;
  for (const TrackedLed* led : group) {
    const cv::Point2d r = led->track.position_px - centre;
    const cv::Point2d relative = led->track.velocity_px_s - velocity;
    radial_sum += relative.dot(r);
    radius_sum += r.dot(r);
  }
  const double scale_rate_per_s = radius_sum > 1e-9 ? radial_sum / radius_sum : 0.0;
  const cv::Point2d offset = p - centre;
  const cv::Point2d expected = velocity + offset * scale_rate_per_s;
  const double allowed_px_s =
      settings_.consistency_speed_px_s + settings_.consistency_expansion_per_s * std::hypot(offset.x, offset.y);
  return distance(candidate.track.velocity_px_s, expected) <= allowed_px_s;
}

void Tracker::confirmTracks(Step& step) {
  std::size_t confirmed = associator_.confirmedCount();
  const std::size_t cap = std::max<std::size_t>(1, step.input.led_count);
  const bool group_rule = state_ == TrackerState::Tracking && confirmed > 0;
  for (auto& led : associator_.tracks()) {
    if (confirmed >= cap) break;
    if (led.track.confirmed || led.track.consecutive_misses > 0) continue;
    if (!group_rule && restartIfMoved(led, step.now_s)) continue;
    // Where the pose predicts an LED no tracked LED covers, the pose vouches for the newcomer.
    const bool predicted = group_rule && atFreeExpectedPosition(step, led);
    const double persistence_s = predicted ? settings_.search_persistence_s : settings_.persistence_s;
    if (led.persistedS(step.now_s) < persistence_s || led.hitFraction() < settings_.min_hit_fraction) {
      continue;
    }
    if (group_rule && !predicted && !consistentWithGroup(led)) continue;
    led.track.confirmed = true;
    ++confirmed;
    if (state_ == TrackerState::Tracking) {
      step.output.events.push_back("track " + std::to_string(led.track.id) + " confirmed: persisted " +
                                   fixed(led.persistedS(step.now_s), 1) + " s, " +
                                   (predicted ? "where the pose predicts an LED" : "moving with the tracked LEDs"));
    }
  }
  // This frame's tracks are final here (only clearing them follows, and a cleared watched LED
  // is simply not found): choose the watched LED once, for the controller and the output.
  updateWatchedBlob();
}

bool Tracker::atFreeExpectedPosition(const Step& step, const TrackedLed& candidate) const {
  const double radius_px = settings_.search_radius_px;
  if (radius_px <= 0.0) return false;
  for (const auto& expected : step.input.expected_led_px) {
    if (distance(candidate.last_measured_px, expected) > radius_px) continue;
    // Taken when a confirmed LED seen this frame is already there (a second blob beside a
    // tracked LED is a fragment or a reflection, not another LED).
    const bool taken = std::any_of(associator_.tracks().begin(), associator_.tracks().end(), [&](const TrackedLed& led) {
      return led.track.confirmed && led.track.consecutive_misses == 0 &&
             distance(led.track.position_px, expected) <= radius_px;
    });
    if (!taken) return true;
  }
  return false;
}

std::size_t Tracker::confirmedSeenFor(double now_s, double duration_s) const {
  return static_cast<std::size_t>(
      std::count_if(associator_.tracks().begin(), associator_.tracks().end(), [&](const TrackedLed& led) {
        return led.track.confirmed && led.track.consecutive_misses == 0 && now_s - led.streak_start_s >= duration_s;
      }));
}

bool Tracker::staysPut(const TrackedLed& led, double now_s) const {
  // "Staying put" allows the slow drift of a UUV holding station far away (its sway moves the
  // image a few px/s), not the faster crossing of marine life.
  const double allowed_drift_px = settings_.acquire_drift_px + settings_.acquire_drift_speed_px_s * led.persistedS(now_s);
  return distance(led.last_measured_px, led.first_position_px) <= allowed_drift_px;
}

bool Tracker::restartIfMoved(TrackedLed& led, double now_s) const {
  if (staysPut(led, now_s)) return false;
  // It left its spot: it must stay put for the whole persistence time from here.
  led.first_position_px = led.last_measured_px;
  led.track.first_seen_s = now_s;
  led.track.hits = 1;
  led.track.age_frames = 0;
  return true;
}

bool Tracker::confirmByModelFit(Step& step) {
  if (!step.input.fit_model || settings_.model_fit_min_leds == 0) return false;
  std::vector<TrackedLed*> ready;
  for (auto& led : associator_.tracks()) {
    const int index = led.track.detection_index;
    if (index < 0 || static_cast<std::size_t>(index) >= step.detections.size() || led.track.consecutive_misses > 0)
      continue;
    if (led.track.confirmed) {
      // While tracking, what is followed is offered with the newcomers: the fit keeps it when
      // it is one of the UUV's LEDs (the blob homed on while the UUV was far) and not when not.
      if (state_ == TrackerState::Tracking) ready.push_back(&led);
      continue;
    }
    // A light crossing the image is never offered: the fit must not take it for the LED whose
    // place it happens to pass.
    if (restartIfMoved(led, step.now_s)) continue;
    if (led.persistedS(step.now_s) < settings_.model_fit_persistence_s ||
        led.hitFraction() < settings_.min_hit_fraction)
      continue;
    ready.push_back(&led);
  }
  if (ready.size() < settings_.model_fit_min_leds) return false;
  // The most certain first. A layout must explain most of what it is given (a few LED-like
  // points picked out of many fit some pose by chance), so the fit is tried on as many as the
  // model has LEDs, then with two more for an LED outranked by clutter.
  const auto certainty = [&](const TrackedLed* led) {
    return step.detections[static_cast<std::size_t>(led->track.detection_index)].certainty;
  };
  std::stable_sort(ready.begin(), ready.end(),
                   [&](const TrackedLed* a, const TrackedLed* b) { return certainty(a) > certainty(b); });
  const std::size_t led_count = std::max<std::size_t>(settings_.model_fit_min_leds, step.input.led_count);
  ModelFit fit;
  std::vector<TrackedLed*> fitted;
  std::size_t offered = 0;
  for (const std::size_t cap : {led_count, led_count + 2}) {
    const std::size_t count = std::min(cap, ready.size());
    if (count <= offered) break;  // no more to offer
    offered = count;
    std::vector<std::size_t> indices;
    indices.reserve(count);
    for (std::size_t i = 0; i < count; ++i) indices.push_back(static_cast<std::size_t>(ready[i]->track.detection_index));
    fit = step.input.fit_model(indices);
    if (fit.ambiguous || !(fit.reprojection_rms_px <= settings_.model_fit_max_rms_px)) continue;
    fitted.clear();
    for (std::size_t i = 0; i < count; ++i) {
      const auto index = static_cast<std::size_t>(ready[i]->track.detection_index);
      if (std::find(fit.detection_indices.begin(), fit.detection_indices.end(), index) != fit.detection_indices.end())
        fitted.push_back(ready[i]);
    }
    if (fitted.size() >= settings_.model_fit_min_leds) break;
  }
  if (fitted.size() < settings_.model_fit_min_leds) return false;
  double persisted_s = std::numeric_limits<double>::infinity();
  for (TrackedLed* led : fitted) {
    led->track.confirmed = true;
    persisted_s = std::min(persisted_s, led->persistedS(step.now_s));
  }
  if (state_ == TrackerState::Tracking) {
    // Re-anchored: the tracks that fit the model are the UUV, and what was followed without
    // them is not (it goes back to a tentative track).
    std::size_t released = 0;
    for (auto& led : associator_.tracks()) {
      if (!led.track.confirmed || std::find(fitted.begin(), fitted.end(), &led) != fitted.end()) continue;
      led.track.confirmed = false;
      ++released;
    }
    step.output.events.push_back(plural(fitted.size(), "track") + " fit the UUV model while tracking (reprojection RMS " +
                                 fixed(fit.reprojection_rms_px, 2) + " px, range " + fixed(fit.range_m, 1) + " m); " +
                                 plural(released, "followed track") + " released");
    controller_->reset();
    last_confirmed_hit_s_ = step.now_s;
    updateWatchedBlob();
    return true;
  }
  transition(step, TrackerState::Tracking,
             plural(fitted.size(), "track") + " fit the UUV model after " + fixed(persisted_s, 1) +
                 " s (reprojection RMS " + fixed(fit.reprojection_rms_px, 2) + " px, range " + fixed(fit.range_m, 1) +
                 " m)");
  updateWatchedBlob();
  return true;
}

void Tracker::handleAcquiring(Step& step) {
  associate(step);
  if (confirmByModelFit(step)) return;
  confirmTracks(step);
  const std::size_t confirmed = associator_.confirmedCount();
  if (confirmed >= settings_.acquire_min_tracks) {
    double persisted_s = std::numeric_limits<double>::infinity();
    for (const auto& led : associator_.tracks()) {
      if (led.track.confirmed) persisted_s = std::min(persisted_s, led.persistedS(step.now_s));
    }
    transition(step, TrackerState::Tracking,
               plural(confirmed, "track") + " persisted " + fixed(persisted_s, 1) + " s within " +
                   fixed(settings_.acquire_drift_px + settings_.acquire_drift_speed_px_s * persisted_s, 1) + " px");
  }
}

void Tracker::handleTracking(Step& step) {
  associate(step);
  // Followed without a pose (fewer confirmed LEDs in view than a layout needs, as when one blob
  // is homed on): the tracks around it may be the UUV while the blob is not (a stray lamp taken
  // for the homing LED before the UUV could be resolved). The group rule below only admits
  // newcomers moving with what is followed, so a fit of the model to the persistent newcomers
  // re-anchors the lock instead.
  if (confirmedSeenFor(step.now_s, 0.0) < 3) confirmByModelFit(step);
  confirmTracks(step);
  std::size_t confirmed = 0;
  for (const auto& led : associator_.tracks()) {
    if (!led.track.confirmed) continue;
    ++confirmed;
    if (led.track.consecutive_misses == 0) last_confirmed_hit_s_ = step.now_s;
  }
  const double unseen_s = step.now_s - last_confirmed_hit_s_;
  if (confirmed == 0) {
    transition(step, TrackerState::Lost, "every confirmed track dropped");
  } else if (unseen_s >= settings_.lost_after_s) {
    transition(step, TrackerState::Lost,
               "no confirmed track seen for " + fixed(unseen_s, 1) + " s (" + plural(confirmed, "track") + " waiting)");
  } else {
    runExposureController(step);
  }
}

void Tracker::handleLost(Step& step) {
  associate(step);
  confirmTracks(step);
  const double lost_s = step.now_s - state_since_s_;
  const std::size_t seen = confirmedSeenFor(step.now_s, settings_.reacquire_s);
  const std::size_t needed = std::min(settings_.acquire_min_tracks, std::max<std::size_t>(1, associator_.confirmedCount()));
  if (seen >= needed && seen > 0) {
    transition(step, TrackerState::Tracking,
               plural(seen, "track") + " seen again for " + fixed(settings_.reacquire_s, 1) + " s after " +
                   fixed(lost_s, 1) + " s lost");
  } else if (lost_s >= settings_.lost_timeout_s) {
    transition(step, TrackerState::Initializing,
               "nothing seen again for " + fixed(lost_s, 1) + " s (timeout " + fixed(settings_.lost_timeout_s, 1) +
                   " s)");
  } else {
    raiseExposureWhileLost(step);
  }
}

const TrackedLed* Tracker::watchedBlob() const {
  for (const auto& led : associator_.tracks()) {
    if (watched_track_id_ && led.track.id == *watched_track_id_) return &led;
  }
  return nullptr;
}

void Tracker::updateWatchedBlob() {
  // The report watches the largest blob. Near the UUV its nose LED outshines the fin LEDs (the
  // fins are farther and behind more water), so an exposure held for the largest blob lets the
  // fins fade; "smallest" holds the dimmest tracked LED in the band instead.
  const bool smallest = settings_.exposure_blob == "smallest";
  const auto better = [smallest](const TrackedLed& a, const TrackedLed* b) {
    return b == nullptr || (smallest ? a.track.last_detection.area_px < b->track.last_detection.area_px
                                     : a.track.last_detection.area_px > b->track.last_detection.area_px);
  };
  // A track only the active search keeps (its blob below the certainty any state asks for) is
  // a poor guide: chasing a glow at the hull's edge would run the exposure away. Such tracks
  // are watched only when no other is seen (every LED faint: the exposure must rise).
  const double steering_certainty = std::min(settings_.min_certainty, settings_.acquiring_min_certainty);
  const TrackedLed* best = nullptr;
  const TrackedLed* best_preferred = nullptr;
  const TrackedLed* current = nullptr;
  const TrackedLed* current_preferred = nullptr;
  for (const double floor : {steering_certainty, 0.0}) {
    const auto eligible = [floor](const TrackedLed& led) {
      return led.track.confirmed && led.track.consecutive_misses == 0 &&
             std::isfinite(led.track.last_detection.area_px) && led.track.last_detection.certainty >= floor;
    };
    for (const auto& led : associator_.tracks()) {
      if (!eligible(led)) continue;
      const bool preferred = !settings_.exposure_blob_detector.empty() &&
                             led.track.last_detection.foundBy(settings_.exposure_blob_detector);
      const bool is_current = watched_track_id_ && led.track.id == *watched_track_id_;
      if (better(led, best)) best = &led;
      if (is_current) current = &led;
      if (preferred && better(led, best_preferred)) best_preferred = &led;
      if (preferred && is_current) current_preferred = &led;
    }
    if (best != nullptr) break;
  }
  // Blobs of the preferred detector first, as the report's controller reads threshold blobs.
  if (best_preferred != nullptr) {
    best = best_preferred;
    current = current_preferred;
  }
  if (best == nullptr) {
    watched_track_id_.reset();
    return;
  }
  if (current != nullptr && current != best) {
    // Keep the watched LED unless the extreme one beats it clearly: two LEDs of about the same
    // size would otherwise take turns, and each turn looks like a jump in area to the controller.
    const double current_area = std::max(current->track.last_detection.area_px, 1e-9);
    const double best_area = std::max(best->track.last_detection.area_px, 1e-9);
    const double ratio = smallest ? best_area / current_area : current_area / best_area;
    if (ratio > settings_.exposure_blob_switch_ratio) best = current;
  }
  watched_track_id_ = best->track.id;
}

// The clutter answered a cut when its summed certainty fell by at least a tenth (pixel noise
// moves it by less).
constexpr double kClutterAnsweredRatio = 0.9;

bool Tracker::holdBelowAmbient(Step& step) {
  std::vector<bool> tracked(step.detections.size(), false);
  for (const auto& led : associator_.tracks()) {
    const int index = led.track.detection_index;
    if (led.track.confirmed && index >= 0 && static_cast<std::size_t>(index) < tracked.size())
      tracked[static_cast<std::size_t>(index)] = true;
  }
  std::size_t untracked = 0;
  double clutter_certainty = 0.0;
  for (std::size_t i = 0; i < step.detections.size(); ++i) {
    if (tracked[i] || step.detections[i].certainty < settings_.acquiring_min_certainty) continue;
    ++untracked;
    clutter_certainty += step.detections[i].certainty;
  }
  if (untracked <= std::max<std::size_t>(1, step.input.led_count)) return false;
  const double applied = step.input.applied_exposure_us;
  const double ceiling_us = std::max(step.limits.min_us, applied * settings_.init_exposure_step);
  // Below the ceiling already: lower it again only while the clutter answers (ambient light
  // dims with the exposure; a field of lamps does not, and chasing it would lose the LEDs).
  if (ambient_ceiling_us_ && applied <= *ambient_ceiling_us_ * (1.0 + settings_.exposure_settle_tolerance) &&
      clutter_certainty >= kClutterAnsweredRatio * ambient_clutter_certainty_)
    return false;
  ambient_ceiling_us_ = ambient_ceiling_us_ ? std::min(*ambient_ceiling_us_, ceiling_us) : ceiling_us;
  ambient_clutter_certainty_ = clutter_certainty;
  step.output.events.push_back(plural(untracked, "untracked candidate") + " at " + appliedExposureText(step.input) +
                               ": the ambient light is up; exposure kept at or below " +
                               fixed(*ambient_ceiling_us_, 0) + " us");
  if (const auto lower = limitedCommand(*ambient_ceiling_us_, applied, step.limits)) command(step, *lower);
  controller_->reset();
  return true;
}

void Tracker::runExposureController(Step& step) {
  if (!step.can_command || !step.settled) return;
  if (holdBelowAmbient(step)) return;
  ExposureMeasurement measurement;
  measurement.frame_time_s = step.now_s;
  measurement.applied_exposure_us = step.input.applied_exposure_us;
  if (const TrackedLed* led = watchedBlob()) {
    const Detection* blob = &led->track.last_detection;
    measurement.has_blob = true;
    measurement.blob_track_id = led->track.id;
    measurement.blob_area_px = blob->area_px;
    measurement.peak_fraction = blob->full_scale > 0.0 ? blob->peak_intensity / blob->full_scale : 0.0;
    measurement.saturated_fraction = blob->saturated_fraction;
  }
  if (auto next = controller_->update(measurement, step.limits)) {
    if (ambient_ceiling_us_ && *next > *ambient_ceiling_us_) {
      next = *ambient_ceiling_us_ > step.input.applied_exposure_us
                 ? limitedCommand(*ambient_ceiling_us_, step.input.applied_exposure_us, step.limits)
                 : std::nullopt;
    }
    if (next) command(step, *next);
  }
}

void Tracker::raiseExposureWhileLost(Step& step) {
  if (!step.can_command || !step.settled) return;
  const double applied = step.input.applied_exposure_us;
  double ceiling_us =
      std::min(step.limits.max_us, std::max(lost_start_exposure_us_, step.limits.min_us) * settings_.lost_max_exposure_factor);
  if (ambient_ceiling_us_) ceiling_us = std::min(ceiling_us, std::max(*ambient_ceiling_us_, step.limits.min_us));
  const double elapsed_s = step.now_s - lost_last_step_s_;
  if (applied >= ceiling_us || elapsed_s <= 0.0) return;
  const double next = std::min(ceiling_us, applied * std::pow(settings_.lost_exposure_rate_per_s, elapsed_s));
  if (const auto raised = limitedCommand(next, applied, step.limits)) {
    command(step, *raised);
    lost_last_step_s_ = step.now_s;
  }
}

void Tracker::fillOutput(Step& step) {
  TrackerOutput& output = step.output;
  output.state = state_;
  for (const auto& led : associator_.tracks()) {
    if (state_ == TrackerState::Tracking && led.track.confirmed && led.track.consecutive_misses == 0) {
      output.tracks.push_back(led.track);
    } else {
      output.tentative_tracks.push_back(led.track);
    }
  }
  if (const TrackedLed* led = watchedBlob()) output.blob_area_px = led->track.last_detection.area_px;
  switch (state_) {
    case TrackerState::Initializing: output.min_certainty = settings_.init_min_certainty; break;
    case TrackerState::Tracking: output.min_certainty = settings_.min_certainty; break;
    case TrackerState::Acquiring:
    case TrackerState::Lost: output.min_certainty = settings_.acquiring_min_certainty; break;
  }
}

void Tracker::buildRegionsOfInterest(Step& step) {
  // Searching states look everywhere; Tracking looks around the tracks and the UUV, with a full
  // scan every N frames so that LEDs outside the windows are still found.
  if (state_ != TrackerState::Tracking || frames_in_state_ % settings_.full_scan_every_frames == 0) return;
  RegionsOfInterestBuilder builder(step.input.image_size_px);
  const double next_s = step.now_s + std::max(0.0, last_interval_s_);
  std::vector<cv::Point2d> confirmed_positions;
  double largest_side_px = 0.0;
  for (const auto& led : associator_.tracks()) {
    const cv::Point2d centre = associator_.predict(led, next_s);
    const cv::Rect box = led.track.last_detection.bounding_box;
    const double blob_side_px = static_cast<double>(std::max(box.width, box.height));
    largest_side_px = std::max(largest_side_px, blob_side_px);
    const double side = std::max(settings_.roi_size_px, settings_.roi_blob_factor * blob_side_px);
    builder.addSquare(centre, side);
    if (led.track.confirmed) confirmed_positions.push_back(centre);
  }
  // Active search: a window wherever the pose puts a model LED, tracked or not.
  if (settings_.search_radius_px > 0.0) {
    for (const auto& expected : step.input.expected_led_px)
      builder.addSquare(expected, std::max(settings_.roi_size_px, 2.0 * settings_.search_radius_px));
  }
  if (!confirmed_positions.empty() && confirmed_positions.size() < step.input.led_count) {
    // Where the UUV's other LEDs can be: the confirmed ones' box grown by the group margin.
    double min_x = confirmed_positions.front().x, max_x = min_x;
    double min_y = confirmed_positions.front().y, max_y = min_y;
    for (const auto& p : confirmed_positions) {
      min_x = std::min(min_x, p.x);
      max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y);
      max_y = std::max(max_y, p.y);
    }
    const double extent = std::max(max_x - min_x, max_y - min_y);
    const double margin = std::max({settings_.group_margin_px, settings_.group_margin_fraction * extent,
                                    0.5 * settings_.roi_size_px, settings_.roi_blob_factor * largest_side_px});
    builder.addBox(min_x - margin, min_y - margin, max_x + margin, max_y + margin);
  }
  step.output.regions_of_interest = builder.merged();
}

std::optional<double> Tracker::trackedSeparationPx() const {
  std::optional<double> largest;
  const auto& tracks = associator_.tracks();
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    if (!tracks[i].track.confirmed || tracks[i].track.consecutive_misses > 0) continue;
    for (std::size_t j = i + 1; j < tracks.size(); ++j) {
      if (!tracks[j].track.confirmed || tracks[j].track.consecutive_misses > 0) continue;
      const double d = distance(tracks[i].track.position_px, tracks[j].track.position_px);
      if (!largest || d > *largest) largest = d;
    }
  }
  return largest;
}

void Tracker::updateSchedule(Step& step) {
  if (schedule_.by == ScheduleVariable::SeparationPx) {
    if (state_ == TrackerState::Tracking) {
      // In the reference camera's pixels, as the stages' bounds are declared.
      if (const auto separation = trackedSeparationPx()) schedule_value_ = *separation / scene_scale_;
    }
  } else if (step.input.range_m && std::isfinite(*step.input.range_m) && *step.input.range_m > 0.0) {
    schedule_value_ = *step.input.range_m;
  }
  std::map<std::string, ParameterSet> overrides =
      schedule_value_ ? schedule_.evaluate(*schedule_value_) : schedule_.farthest();

  ParameterSet tracker;
  if (const auto it = overrides.find(std::string(kTrackerOwner)); it != overrides.end()) {
    tracker = it->second;
    overrides.erase(it);
  }
  if (!sameValues(tracker, tracker_overrides_)) {
    if (Status status = applySettings(base_, tracker); !status) {
      step.output.events.push_back("schedule: tracker overrides not applied: " + status.message());
    }
  }

  for (const auto& [owner, set] : overrides) {
    const auto previous = emitted_overrides_.find(owner);
    if (!schedule_emitted_ || previous == emitted_overrides_.end() || !sameValues(previous->second, set)) {
      step.output.scheduled_parameters[owner] = set;
    }
  }
  for (const auto& [owner, set] : emitted_overrides_) {
    if (overrides.count(owner) == 0 && !set.empty()) step.output.scheduled_parameters[owner] = ParameterSet{};
  }
  emitted_overrides_ = std::move(overrides);
  schedule_emitted_ = true;
}

}  // namespace docksight::core
