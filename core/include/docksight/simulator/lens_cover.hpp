#pragma once
// A camera's lens covered for a while (a hand over the port, silt, a passing hull): no light
// reaches the sensor, so the frame is the sensor's own dark current and read noise, and no LED
// is visible in its truth. `simulate --cover [CAMERA:]FROM-TO` renders it, to show what the
// pipeline (and, on a rig, the other cameras) does while one view is blind.
#include <string>
#include <vector>

#include "docksight/simulator/scene_conditions.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

// Scenario time [from_s, to_s): from the frame stamped from_s up to, not including, to_s.
struct CoverInterval final {
  double from_s = 0.0;
  double to_s = 0.0;
  bool operator==(const CoverInterval&) const = default;
};

// "FROM-TO" in seconds of scenario time, 0 <= FROM < TO <= 1e6 (e.g. "2.5-4"); the message
// names what is wrong.
Result<CoverInterval> parseCoverInterval(const std::string& text);

// Whether any interval covers the moment `time_s`.
bool coveredAt(const std::vector<CoverInterval>& intervals, double time_s);

// The conditions of a frame taken through a covered lens: no LED, no daylight, no lamp, no
// lit structure; the water's and the sensor's own settings (depth, bit depth, noise) stay.
SceneConditions coveredConditions(SceneConditions conditions);

}  // namespace docksight::core
