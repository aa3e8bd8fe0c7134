#pragma once
// The tracker's parameters (owner "tracker" in the configuration) as one typed value. Each is
// declared once, in trackerParameterBinder()'s table (tracker_settings.cpp): name, member,
// default, range, unit and help. Durations are seconds of frame time.
#include <cstddef>
#include <string>

#include "docksight/parameter_binding.hpp"
#include "docksight/status.hpp"
#include "docksight/tracking/band_exposure_controller.hpp"
#include "docksight/tracking/report_exposure_controller.hpp"
#include "docksight/tracking/track_associator.hpp"

namespace docksight::core {

enum class ExposureControllerKind { Report = 1, Band };

struct TrackerSettings final {
  // Initializing: start long, shorten until nothing is seen, hold.
  double init_start_exposure_us{};
  double init_exposure_step{};
  double init_min_certainty{};
  double init_saturated_px{};
  double init_hold_s{};
  double init_timeout_s{};
  // A candidate back where a shortening shed a light, after at least this long away, is a
  // brightening light (an approaching UUV's LED) and is not chased (0: every one is).
  double init_return_min_absence_s{};
  // Acquiring: held exposure, high sensitivity, persistence in the same spot.
  double acquiring_min_certainty{};
  double persistence_s{};
  double min_hit_fraction{};
  double acquire_drift_px{};
  double acquire_drift_speed_px_s{};
  std::size_t acquire_min_tracks{};
  // Model-vouched acquisition (Initializing, Acquiring, and Tracking without a pose): tentative
  // tracks that fit the UUV model together are confirmed at once; the model's geometry, not a
  // long wait, tells LEDs from clutter.
  double model_fit_persistence_s{};
  std::size_t model_fit_min_leds{};
  double model_fit_max_rms_px{};
  // Tracking.
  double min_certainty{};
  double gate_px{};
  double max_speed_px_s{};
  double consistency_speed_px_s{};
  double consistency_expansion_per_s{};
  double group_margin_px{};
  double group_margin_fraction{};
  double lost_after_s{};
  // Active search where the last pose puts the model's LEDs.
  double search_radius_px{};
  double search_min_certainty{};
  double search_persistence_s{};
  // Lost.
  double reacquire_s{};
  double lost_timeout_s{};
  double lost_exposure_rate_per_s{};
  double lost_max_exposure_factor{};
  double lost_gate_growth_px_s{};
  // Association.
  AssociationSettings association;
  // Regions of interest for the detectors.
  double roi_size_px{};
  double roi_blob_factor{};
  std::size_t full_scan_every_frames{};
  // Exposure control.
  ExposureControllerKind exposure_controller = ExposureControllerKind::Report;
  std::string exposure_blob_detector;
  std::string exposure_blob;  // "largest" or "smallest"
  // The watched blob is kept until another is smaller (for "smallest"; larger for "largest")
  // by this ratio of areas: LEDs of about the same size do not take turns.
  double exposure_blob_switch_ratio{};
  double exposure_settle_tolerance{};
  double exposure_settle_timeout_s{};
  // The target band (exposure_low_area_px, exposure_high_area_px) is the report controller's;
  // trackerSettingsFrom() hands it to the band controller too.
  ReportExposureSettings report;
  BandExposureSettings band;
};

const ParameterBinder<TrackerSettings>& trackerParameterBinder();
ParameterSchema trackerSchema();
// Every parameter at its declared default, with the derived values filled in.
TrackerSettings defaultTrackerSettings();
// `values` are checked against trackerSchema(); names not given take their defaults. Fails on
// inconsistent combinations (e.g. the band's low area not below its high area).
Result<TrackerSettings> trackerSettingsFrom(const ParameterSet& values);
// The settings as they apply to a camera whose focal length is `scene_scale` times the
// reference camera's (sceneScale in detection/scene_scale.hpp): the declared pixel lengths and
// pixel speeds are the reference camera's and grow with the scale, blob areas in proportion too
// (a sharp core of a few pixels inside an angular glow), so
// one configuration serves a 696x520 and a 1392x1040 camera alike. A scale that is not finite
// and positive leaves them as declared.
TrackerSettings scaledToScene(TrackerSettings settings, double scene_scale);

}  // namespace docksight::core
