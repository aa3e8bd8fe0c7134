#pragma once
// A trial's pose errors, kept as sums per cell (true-range bin x LED count) so that trials
// merge exactly: the count, sum and sum of squares of every error quantity. Bias, standard
// deviation and confidence intervals are computed from these by the error model
// (error_model.hpp), never from rounded per-trial figures.
#include <array>
#include <cstddef>
#include <map>
#include <string>

#include <QJsonArray>

#include "docksight/pose/pose_error_statistics.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

// Error quantities, estimate - truth: range in % of the true range and in metres, then
// bearing, elevation, roll, pitch and yaw in degrees. In this order everywhere.
inline constexpr std::size_t kStudyQuantities = 7;
inline constexpr const char* kStudyQuantityNames[kStudyQuantities] = {
    "range_pct", "range_m", "bearing_deg", "elevation_deg", "roll_deg", "pitch_deg", "yaw_deg"};
using StudyErrors = std::array<double, kStudyQuantities>;

StudyErrors studyErrorsOf(const PoseErrorSample& sample);
// LED-count class of a solution: 3, 4, or 5 for five or more.
int ledCountClass(int n_leds);

struct ErrorSums final {
  std::size_t count = 0;
  StudyErrors sum{};
  StudyErrors sum_sq{};

  void add(const StudyErrors& errors);
  void merge(const ErrorSums& other);
  double mean(std::size_t quantity) const;
  // Sample variance (n - 1); 0 for fewer than two errors.
  double variance(std::size_t quantity) const;
};

struct ErrorCellKey final {
  int range_bin = 0;  // covers [range_bin * width, (range_bin + 1) * width) of true range
  int led_count = 3;
  auto operator<=>(const ErrorCellKey&) const = default;
};

class TrialErrorCells final {
 public:
  explicit TrialErrorCells(double range_bin_m) : range_bin_m_(range_bin_m) {}

  void add(const PoseErrorSample& sample);
  const std::map<ErrorCellKey, ErrorSums>& cells() const { return cells_; }
  double rangeBinWidth_m() const { return range_bin_m_; }

  // [{"range_bin_low_m", "range_bin_high_m", "led_count", "count", "sum": {quantity: ...},
  //   "sum_sq": {...}}, ...] in key order.
  QJsonArray toJson() const;
  // Reads toJson()'s array back; `context` (file and field) begins every message.
  static Result<TrialErrorCells> fromJson(const QJsonArray& json, double range_bin_m, const std::string& context);

 private:
  double range_bin_m_;
  std::map<ErrorCellKey, ErrorSums> cells_;
};

}  // namespace docksight::core
