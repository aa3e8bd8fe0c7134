#include "docksight/study/trial_error_cells.hpp"

#include <cmath>

#include <QJsonObject>

namespace docksight::core {

StudyErrors studyErrorsOf(const PoseErrorSample& sample) {
  StudyErrors errors{};
  errors[0] = sample.error[0];
  errors[1] = sample.error[0] / 100.0 * sample.true_range_m;
  for (std::size_t k = 1; k < kPoseErrorComponents; ++k) errors[k + 1] = sample.error[k];
  return errors;
}

int ledCountClass(int n_leds) { return n_leds >= 5 ? 5 : (n_leds <= 3 ? 3 : 4); }

void ErrorSums::add(const StudyErrors& errors) {
  ++count;
  for (std::size_t q = 0; q < kStudyQuantities; ++q) {
    sum[q] += errors[q];
    sum_sq[q] += errors[q] * errors[q];
  }
}

void ErrorSums::merge(const ErrorSums& other) {
  count += other.count;
  for (std::size_t q = 0; q < kStudyQuantities; ++q) {
    sum[q] += other.sum[q];
    sum_sq[q] += other.sum_sq[q];
  }
}

double ErrorSums::mean(std::size_t quantity) const {
  return count ? sum[quantity] / static_cast<double>(count) : 0.0;
}

double ErrorSums::variance(std::size_t quantity) const {
  if (count < 2) return 0.0;
  const double n = static_cast<double>(count);
  // Rounding can leave a tiny negative for errors that are all equal.
  return std::max(0.0, (sum_sq[quantity] - sum[quantity] * sum[quantity] / n) / (n - 1.0));
}

void TrialErrorCells::add(const PoseErrorSample& sample) {
  const ErrorCellKey key{static_cast<int>(std::floor(sample.true_range_m / range_bin_m_)), ledCountClass(sample.n_leds)};
  cells_[key].add(studyErrorsOf(sample));
}

QJsonArray TrialErrorCells::toJson() const {
  QJsonArray array;
  for (const auto& [key, sums] : cells_) {
    QJsonObject sum, sum_sq;
    for (std::size_t q = 0; q < kStudyQuantities; ++q) {
      sum.insert(QLatin1String(kStudyQuantityNames[q]), sums.sum[q]);
      sum_sq.insert(QLatin1String(kStudyQuantityNames[q]), sums.sum_sq[q]);
    }
    array.append(QJsonObject{{"range_bin_low_m", key.range_bin * range_bin_m_},
                             {"range_bin_high_m", (key.range_bin + 1) * range_bin_m_},
                             {"led_count", key.led_count},
                             {"count", static_cast<qint64>(sums.count)},
                             {"sum", sum},
                             {"sum_sq", sum_sq}});
  }
  return array;
}

Result<TrialErrorCells> TrialErrorCells::fromJson(const QJsonArray& json, double range_bin_m,
                                                  const std::string& context) {
  TrialErrorCells cells(range_bin_m);
  for (qsizetype i = 0; i < json.size(); ++i) {
    const std::string where = context + "[" + std::to_string(i) + "]";
    const QJsonObject cell = json.at(i).toObject();
    const double low = cell.value("range_bin_low_m").toDouble(std::nan(""));
    const int led_count = cell.value("led_count").toInt(0);
    const double count = cell.value("count").toDouble(-1.0);
    if (!std::isfinite(low) || low < 0.0) return Status::error(where + ": 'range_bin_low_m' must be a number >= 0");
    if (led_count < 3 || led_count > 5) return Status::error(where + ": 'led_count' must be 3, 4 or 5");
    if (!(count >= 1.0) || std::floor(count) != count) return Status::error(where + ": 'count' must be a whole number >= 1");
    const ErrorCellKey key{static_cast<int>(std::lround(low / range_bin_m)), led_count};
    if (std::abs(key.range_bin * range_bin_m - low) > 1e-9 * std::max(1.0, low))
      return Status::error(where + ": 'range_bin_low_m' " + std::to_string(low) +
                           " is not a multiple of the plan's range_bin_m " + std::to_string(range_bin_m));
    ErrorSums sums;
    sums.count = static_cast<std::size_t>(count);
    for (const char* field : {"sum", "sum_sq"}) {
      const QJsonObject values = cell.value(QLatin1String(field)).toObject();
      for (std::size_t q = 0; q < kStudyQuantities; ++q) {
        const QJsonValue v = values.value(QLatin1String(kStudyQuantityNames[q]));
        if (!v.isDouble()) return Status::error(where + ": '" + field + "." + kStudyQuantityNames[q] + "' is missing");
        (std::string(field) == "sum" ? sums.sum : sums.sum_sq)[q] = v.toDouble();
      }
    }
    if (cells.cells_.count(key)) return Status::error(where + ": a second cell for the same range bin and LED count");
    cells.cells_[key] = sums;
  }
  return cells;
}

}  // namespace docksight::core
