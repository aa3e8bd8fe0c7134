#include "docksight/simulator/lens_cover.hpp"

#include <cmath>
#include <sstream>

namespace docksight::core {

namespace {

constexpr double kLongestCover_s = 1.0e6;

bool readSeconds(const std::string& text, double& seconds) {
  if (text.empty()) return false;
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  in >> seconds;
  return in && in.peek() == std::char_traits<char>::eof() && std::isfinite(seconds);
}

}  // namespace

Result<CoverInterval> parseCoverInterval(const std::string& text) {
  const std::string form = "'" + text + "': a cover is FROM-TO in seconds of scenario time, e.g. 2.5-4";
  // The separator is the first '-' after the first character (FROM may not be negative anyway).
  const auto dash = text.find('-', 1);
  if (dash == std::string::npos) return Status::error(form);
  CoverInterval interval;
  if (!readSeconds(text.substr(0, dash), interval.from_s) || !readSeconds(text.substr(dash + 1), interval.to_s))
    return Status::error(form);
  if (interval.from_s < 0.0) return Status::error("'" + text + "': a cover cannot start before 0 s");
  if (!(interval.to_s > interval.from_s))
    return Status::error("'" + text + "': a cover must end after it starts");
  if (interval.to_s > kLongestCover_s) return Status::error("'" + text + "': a cover must end by 1e6 s");
  return interval;
}

bool coveredAt(const std::vector<CoverInterval>& intervals, double time_s) {
  for (const CoverInterval& interval : intervals)
    if (time_s >= interval.from_s && time_s < interval.to_s) return true;
  return false;
}

SceneConditions coveredConditions(SceneConditions conditions) {
  conditions.leds_enabled = false;
  conditions.ambient_scale = 0.0;
  conditions.sun_glare = false;
  conditions.distractors.clear();
  conditions.structures.enabled = false;
  return conditions;
}

}  // namespace docksight::core
