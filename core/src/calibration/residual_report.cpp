#include "docksight/calibration/residual_report.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace docksight::core {

namespace {

struct Accumulator {
  std::size_t count = 0;
  double sum_squares = 0.0;
  double max = 0.0;

  void add(double distance) {
    ++count;
    sum_squares += distance * distance;
    max = std::max(max, distance);
  }
  ResidualSummary summary() const {
    return {count, count ? std::sqrt(sum_squares / static_cast<double>(count)) : 0.0, max};
  }
};

}  // namespace

ResidualReport residualReport(const std::vector<CalibrationFrame>& frames,
                              const std::vector<CalibrationObservation>& observations, const std::vector<bool>& kept,
                              const CameraModel& camera, const UuvModel& uuv, double range_bin_m) {
  Accumulator overall;
  std::vector<Accumulator> by_led(uuv.leds.size());
  std::map<long long, Accumulator> by_bin;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    if (!kept.empty() && !kept[i]) continue;
    const CalibrationObservation& o = observations[i];
    const Pose& pose = frames[o.frame_index].truth_pose;
    const auto predicted = camera.project(pose.toCamera(uuv.leds[o.led_index].position_m));
    if (!predicted) continue;
    const double distance = (*predicted - o.pixel_px).norm();
    overall.add(distance);
    by_led[o.led_index].add(distance);
    by_bin[static_cast<long long>(std::floor(pose.range_m() / range_bin_m))].add(distance);
  }
  ResidualReport report;
  report.overall = overall.summary();
  for (std::size_t l = 0; l < uuv.leds.size(); ++l) report.by_led.emplace_back(uuv.leds[l].id, by_led[l].summary());
  for (const auto& [bin, accumulator] : by_bin)
    report.by_range.push_back({static_cast<double>(bin) * range_bin_m, static_cast<double>(bin + 1) * range_bin_m,
                               accumulator.summary()});
  return report;
}

}  // namespace docksight::core
