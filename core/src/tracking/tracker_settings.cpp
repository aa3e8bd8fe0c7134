#include "docksight/tracking/tracker_settings.hpp"

#include <cmath>

namespace docksight::core {

namespace {

// The controllers share one target band; the band controller's copy is derived, not declared.
TrackerSettings withDerivedValues(TrackerSettings settings) {
  settings.band.low_area_px = settings.report.low_area_px;
  settings.band.high_area_px = settings.report.high_area_px;
  return settings;
}

}  // namespace

const ParameterBinder<TrackerSettings>& trackerParameterBinder() {
  using Declare = ParameterDeclarations<TrackerSettings>;
  static const ParameterBinder<TrackerSettings> binder({
      // Initializing
      Declare::real("init_start_exposure_us", &TrackerSettings::init_start_exposure_us, 1.0e6, 1.0, 1.0e7, "us",
                    "Initializing starts at this exposure (clamped to the source's limits)"),
      Declare::real("init_exposure_step", &TrackerSettings::init_exposure_step, 0.5, 0.05, 0.95, "ratio",
                    "Initializing multiplies the exposure by this while candidates are seen"),
      Declare::real("init_min_certainty", &TrackerSettings::init_min_certainty, 0.25, 0.0, 1.0, "",
                    "a detection at least this certain counts as a candidate in Initializing"),
      Declare::real("init_saturated_px", &TrackerSettings::init_saturated_px, 3.0, 0.0, 1.0e6, "px",
                    "a blob with at least this many saturated pixels also counts as a candidate in Initializing (0: off)"),
      Declare::real("init_hold_s", &TrackerSettings::init_hold_s, 2.0, 0.0, 600.0, "s",
                    "how long Initializing holds the exposure with no candidate before Acquiring"),
      Declare::real("init_timeout_s", &TrackerSettings::init_timeout_s, 8.0, 0.0, 3600.0, "s",
                    "Initializing goes to Acquiring after this long even if candidates remain (0: never)"),
      Declare::real("init_return_min_absence_s", &TrackerSettings::init_return_min_absence_s, 1.0, 0.0, 600.0, "s",
                    "Initializing: a candidate back where a shortening shed a light, after at least this long away, "
                    "is a brightening light (an approaching UUV's LED), not ambient light: it is not shortened for "
                    "again (0: every candidate is)"),
      // Acquiring
      Declare::real("acquiring_min_certainty", &TrackerSettings::acquiring_min_certainty, 0.1, 0.0, 1.0, "",
                    "minimum certainty in Acquiring and Lost (maximum sensitivity); also keeps existing tracks"),
      Declare::real("persistence_s", &TrackerSettings::persistence_s, 2.0, 0.0, 600.0, "s",
                    "a candidate must be tracked this long before it is reported"),
      Declare::real("min_hit_fraction", &TrackerSettings::min_hit_fraction, 0.7, 0.0, 1.0, "",
                    "fraction of frames since a track started in which it must have been seen"),
      Declare::real("acquire_drift_px", &TrackerSettings::acquire_drift_px, 8.0, 0.0, 10000.0, "px",
                    "in Acquiring and Lost a candidate must stay within this distance of where it appeared"),
      Declare::real("acquire_drift_speed_px_s", &TrackerSettings::acquire_drift_speed_px_s, 20.0, 0.0, 10000.0, "px/s",
                    "plus this much per second it has persisted: the slow drift of a UUV holding station"),
      Declare::integer("acquire_min_tracks", &TrackerSettings::acquire_min_tracks, 1, 1, 1000, "",
                    "confirmed tracks needed to enter Tracking"),
      Declare::real("model_fit_persistence_s", &TrackerSettings::model_fit_persistence_s, 0.5, 0.0, 600.0, "s",
                    "in Acquiring, tentative tracks seen this long (and in min_hit_fraction of their frames) are tried against the UUV model"),
      Declare::integer("model_fit_min_leds", &TrackerSettings::model_fit_min_leds, 4, 0, 1000, "",
                    "that many of them identified and solved as the UUV model: confirmed at once, Tracking (0: off; 3 LEDs fit any triangle, so at least 4 is what vouches)"),
      Declare::real("model_fit_max_rms_px", &TrackerSettings::model_fit_max_rms_px, 1.0, 0.0, 1000.0, "px",
                    "the model fit's reprojection RMS must be at most this, and the pose unambiguous"),
      // Tracking
      Declare::real("min_certainty", &TrackerSettings::min_certainty, 0.35, 0.0, 1.0, "",
                    "minimum certainty for a new track in Tracking (raised from Acquiring's)"),
      Declare::real("gate_px", &TrackerSettings::gate_px, 25.0, 0.5, 10000.0, "px",
                    "a detection joins a track only this close to the track's predicted position"),
      Declare::real("max_speed_px_s", &TrackerSettings::max_speed_px_s, 300.0, 0.0, 1.0e6, "px/s",
                    "a detection that implies a faster image motion since the track's last hit is rejected"),
      Declare::real("consistency_speed_px_s", &TrackerSettings::consistency_speed_px_s, 10.0, 0.0, 1.0e6, "px/s",
                    "a new LED's velocity may differ by this much from the one the tracked LEDs' common motion (shift and image growth) predicts there"),
      Declare::real("consistency_expansion_per_s", &TrackerSettings::consistency_expansion_per_s, 0.1, 0.0, 100.0, "1/s",
                    "plus this rate times its distance from the tracked LEDs' centre"),
      Declare::real("group_margin_px", &TrackerSettings::group_margin_px, 40.0, 0.0, 10000.0, "px",
                    "a new LED must lie within the tracked LEDs' bounding box grown by this"),
      Declare::real("group_margin_fraction", &TrackerSettings::group_margin_fraction, 0.5, 0.0, 100.0, "",
                    "or by this fraction of the box's larger side, whichever is more"),
      Declare::real("lost_after_s", &TrackerSettings::lost_after_s, 0.5, 0.0, 600.0, "s",
                    "Tracking goes to Lost when no confirmed track has been seen for this long"),
      // Active search
      Declare::real("search_radius_px", &TrackerSettings::search_radius_px, 8.0, 0.0, 1000.0, "px",
                    "in Tracking, a detection this close to where the last pose puts a model LED is taken with "
                    "search_min_certainty and a new track there is reported after search_persistence_s (0: off)"),
      Declare::real("search_min_certainty", &TrackerSettings::search_min_certainty, 0.03, 0.0, 1.0, "",
                    "the least certainty of a detection where the pose predicts an LED (a dim LED the exposure "
                    "set for the brightest one leaves faint)"),
      Declare::real("search_persistence_s", &TrackerSettings::search_persistence_s, 0.2, 0.0, 600.0, "s",
                    "a new track where the pose predicts an untracked LED is reported after this long"),
      // Lost
      Declare::real("reacquire_s", &TrackerSettings::reacquire_s, 0.3, 0.0, 600.0, "s",
                    "Lost goes back to Tracking when confirmed tracks have been seen again this long"),
      Declare::real("lost_timeout_s", &TrackerSettings::lost_timeout_s, 5.0, 0.0, 3600.0, "s",
                    "Lost goes to Initializing after this long"),
      Declare::real("lost_exposure_rate_per_s", &TrackerSettings::lost_exposure_rate_per_s, 1.5, 1.0, 100.0, "1/s",
                    "Lost multiplies the exposure by this factor per second"),
      Declare::real("lost_max_exposure_factor", &TrackerSettings::lost_max_exposure_factor, 8.0, 1.0, 1.0e4, "",
                    "Lost raises the exposure to at most this factor of the exposure when the LEDs were lost"),
      Declare::real("lost_gate_growth_px_s", &TrackerSettings::lost_gate_growth_px_s, 20.0, 0.0, 1.0e4, "px/s",
                    "in Lost the gate around the last positions grows at this rate"),
      // Association
      Declare::real("velocity_gain", {&TrackerSettings::association, &AssociationSettings::velocity_gain}, 0.4, 0.0, 1.0, "",
                    "weight of each new image velocity observation"),
      Declare::real("track_coast_s", {&TrackerSettings::association, &AssociationSettings::confirmed_coast_s}, 1.0, 0.0, 600.0, "s",
                    "a confirmed track not seen for this long is dropped"),
      Declare::real("tentative_coast_s", {&TrackerSettings::association, &AssociationSettings::tentative_coast_s}, 0.3, 0.0, 600.0, "s",
                    "a tentative track not seen for this long is dropped"),
      Declare::integer("max_tracks", {&TrackerSettings::association, &AssociationSettings::max_tracks}, 32, 1, 10000, "",
                    "most tracks (confirmed and tentative) kept at once"),
      // Regions of interest
      Declare::real("roi_size_px", &TrackerSettings::roi_size_px, 48.0, 4.0, 100000.0, "px",
                    "side of the search window around each track"),
      Declare::real("roi_blob_factor", &TrackerSettings::roi_blob_factor, 3.0, 1.0, 100.0, "",
                    "the window is at least this many times the blob's larger side"),
      Declare::integer("full_scan_every_frames", &TrackerSettings::full_scan_every_frames, 10, 1, 1000000, "frames",
                    "while tracking, the detectors search the whole frame every N frames (1: always)"),
      // Exposure control
      Declare::choice("exposure_controller",
                      ParameterField<TrackerSettings>::choice(
                          &TrackerSettings::exposure_controller,
                          {{"report", ExposureControllerKind::Report}, {"band", ExposureControllerKind::Band}}),
                      "report", "report: the report's +/-20 % rule; band: log-exposure band controller"),
      Declare::text("exposure_blob_detector", &TrackerSettings::exposure_blob_detector, "",
                    "the controller's blob is one found by this detector (empty: any)"),
      Declare::choice("exposure_blob", &TrackerSettings::exposure_blob, "largest",
                      "which tracked blob the exposure controller holds in its band: the largest (the report) or "
                      "the smallest (keeps the dimmer fin LEDs visible near the UUV)",
                      {"largest", "smallest"}),
      Declare::real("exposure_blob_switch_ratio", &TrackerSettings::exposure_blob_switch_ratio, 0.8, 0.05, 1.0, "",
                    "the watched blob changes to another tracked LED only when that one's area is this ratio of " "it (smallest) or it is this ratio of that one's (largest); 1: always the extreme"),
      Declare::real("exposure_low_area_px", {&TrackerSettings::report, &ReportExposureSettings::low_area_px}, 40.0, 0.0, 1.0e7, "px",
                    "target band: below this blob area the exposure goes up"),
      Declare::real("exposure_high_area_px", {&TrackerSettings::report, &ReportExposureSettings::high_area_px}, 70.0, 0.0, 1.0e7, "px",
                    "target band: above this blob area the exposure goes down"),
      Declare::real("exposure_step_fraction", {&TrackerSettings::report, &ReportExposureSettings::step_fraction}, 0.2, 0.01, 0.9, "",
                    "report controller: step up x(1+f), down x(1-f)"),
      Declare::real("exposure_settle_tolerance", &TrackerSettings::exposure_settle_tolerance, 0.15, 0.0, 10.0, "",
                    "a command counts as applied when the read-back exposure is within this relative error"),
      Declare::real("exposure_settle_timeout_s", &TrackerSettings::exposure_settle_timeout_s, 0.5, 0.0, 60.0, "s",
                    "or after this long (cameras quantise; recordings ignore commands)"),
      Declare::real("band_centre_tolerance_fraction", {&TrackerSettings::band, &BandExposureSettings::centre_tolerance_fraction}, 0.25, 0.0, 0.5, "",
                    "band controller stops within this fraction of the band width of its centre"),
      Declare::real("band_trigger_margin_fraction", {&TrackerSettings::band, &BandExposureSettings::trigger_margin_fraction}, 0.2, 0.0, 0.5, "",
                    "band controller: starts correcting this fraction of the band width inside its edges"),
      Declare::real("band_gain", {&TrackerSettings::band, &BandExposureSettings::gain}, 1.0, 0.05, 1.0, "",
                    "band controller: fraction of the model step taken"),
      Declare::real("band_max_step_ratio", {&TrackerSettings::band, &BandExposureSettings::max_step_ratio}, 2.0, 1.0, 100.0, "",
                    "band controller: largest exposure ratio per command"),
      Declare::real("band_reverse_hold_s", {&TrackerSettings::band, &BandExposureSettings::reverse_hold_s}, 1.0, 0.0, 600.0, "s",
                    "band controller: no reversal of direction sooner than this"),
      Declare::real("band_prior_log_contrast", {&TrackerSettings::band, &BandExposureSettings::prior_log_contrast}, 2.0, 0.05, 100.0, "",
                    "band controller: ln(peak/threshold) assumed before the slope is learned"),
      Declare::real("band_slope_learning", {&TrackerSettings::band, &BandExposureSettings::slope_learning}, 0.5, 0.0, 1.0, "",
                    "band controller: weight of each new slope observation"),
      Declare::real("band_max_saturated_fraction", {&TrackerSettings::band, &BandExposureSettings::max_saturated_fraction}, 0.9, 0.0, 1.0, "",
                    "band controller: above this saturated fraction it nudges down"),
      Declare::real("band_min_peak_fraction", {&TrackerSettings::band, &BandExposureSettings::min_peak_fraction}, 0.5, 0.0, 1.0, "",
                    "band controller: below this peak (fraction of full scale) it nudges up"),
      Declare::real("band_nudge_ratio", {&TrackerSettings::band, &BandExposureSettings::nudge_ratio}, 1.1, 1.0, 10.0, "",
                    "band controller: size of a nudge"),
      Declare::real("band_max_unanswered_raise_ratio", {&TrackerSettings::band, &BandExposureSettings::max_unanswered_raise_ratio}, 4.0, 1.0, 1.0e6, "",
                    "band: the exposure is raised at most this factor above the exposure at which the watched blob last grew "
                    "(a clipped glow or a glint does not grow; chasing it would run the exposure away)"),
  });
  return binder;
}

ParameterSchema trackerSchema() { return trackerParameterBinder().schema(); }

TrackerSettings defaultTrackerSettings() { return withDerivedValues(trackerParameterBinder().defaults()); }

Result<TrackerSettings> trackerSettingsFrom(const ParameterSet& values) {
  const ParameterBinder<TrackerSettings>& binder = trackerParameterBinder();
  auto bound = binder.apply(values, binder.defaults());
  if (!bound) return Status::error("tracker: " + bound.error());
  const TrackerSettings s = withDerivedValues(std::move(bound).value());
  if (!(s.report.low_area_px < s.report.high_area_px)) {
    return Status::error("tracker: exposure_low_area_px (" + toString(ParameterValue{s.report.low_area_px}) +
                         ") must be below exposure_high_area_px (" +
                         toString(ParameterValue{s.report.high_area_px}) + ")");
  }
  if (s.lost_after_s >= s.association.confirmed_coast_s) {
    return Status::error("tracker: lost_after_s must be shorter than track_coast_s, or the tracks are gone before "
                         "Lost can find them again");
  }
  return s;
}

TrackerSettings scaledToScene(TrackerSettings s, double scene_scale) {
  if (!std::isfinite(scene_scale) || scene_scale <= 0.0 || scene_scale == 1.0) return s;
  const double k = scene_scale;
  for (double* length : {&s.acquire_drift_px, &s.acquire_drift_speed_px_s, &s.model_fit_max_rms_px, &s.gate_px,
                         &s.max_speed_px_s, &s.consistency_speed_px_s, &s.group_margin_px, &s.search_radius_px,
                         &s.lost_gate_growth_px_s, &s.roi_size_px}) {
    *length *= k;
  }
  // An LED's blob is a sharp core of a few pixels whatever the lens, inside a glow whose size
  // is an angle: its area grows about in proportion to the focal length, not its square (on
  // the 1392x1040 camera, twice the focal length, the square held blobs so large that the
  // exposure ran to its limit; on the 500 px ring camera it starved the LEDs of light).
  for (double* area : {&s.init_saturated_px, &s.report.low_area_px, &s.report.high_area_px}) *area *= k;
  return withDerivedValues(std::move(s));
}

}  // namespace docksight::core
