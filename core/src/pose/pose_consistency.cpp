#include "docksight/pose/pose_consistency.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

namespace docksight::core {

namespace {

// The regularised lower incomplete gamma function P(a, x) by its power series, summed in log
// space so that the thousands of degrees of freedom of a long run neither overflow nor lose
// the tail.
double lowerRegularisedGamma(double a, double x) {
  if (!(x > 0.0)) return 0.0;
  double term = 1.0 / a;
  double sum = term;
  for (int n = 1; n < 100000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (term < sum * 1e-15) break;
  }
  const double log_value = std::log(sum) + a * std::log(x) - x - std::lgamma(a);
  return std::min(1.0, std::exp(log_value));
}

}  // namespace

double chiSquareCdf(double x, double degrees_of_freedom) {
  if (!(degrees_of_freedom > 0.0) || !(x > 0.0)) return 0.0;
  return lowerRegularisedGamma(0.5 * degrees_of_freedom, 0.5 * x);
}

double chiSquareQuantile(double probability, double degrees_of_freedom) {
  if (!(degrees_of_freedom > 0.0) || !(probability > 0.0)) return 0.0;
  if (!(probability < 1.0)) return std::numeric_limits<double>::infinity();
  // Bisection: the CDF is monotone, and the quantile lies well inside mean + 20 sigma.
  double low = 0.0;
  double high = degrees_of_freedom + 20.0 * std::sqrt(2.0 * degrees_of_freedom) + 50.0;
  for (int i = 0; i < 200 && high - low > 1e-10 * high; ++i) {
    const double middle = 0.5 * (low + high);
    (chiSquareCdf(middle, degrees_of_freedom) < probability ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

double poseNees(const Pose& truth, const PoseSolution& estimate) {
  if (!estimate.covariance || !estimate.covariance->allFinite() || !truth.isFinite() || !estimate.pose.isFinite())
    return -1.0;
  Vector6d error;
  error.head<3>() = estimate.pose.position_m - truth.position_m;
  error[3] = wrapAngle(estimate.pose.roll_rad - truth.roll_rad);
  error[4] = wrapAngle(estimate.pose.pitch_rad - truth.pitch_rad);
  error[5] = wrapAngle(estimate.pose.yaw_rad - truth.yaw_rad);
  const Eigen::LLT<Matrix6d> llt(*estimate.covariance);
  if (llt.info() != Eigen::Success) return -1.0;
  const double nees = error.dot(llt.solve(error));
  return std::isfinite(nees) && nees >= 0.0 ? nees : -1.0;
}

void PoseConsistency::add(const Pose& truth, const PoseSolution& estimate) {
  if (!estimate.valid || estimate.homing_only) return;
  const double nees = poseNees(truth, estimate);
  if (nees < 0.0) return;
  samples_.push_back({nees, estimate.n_leds});
}

NeesSummary PoseConsistency::summary(int min_leds) const {
  std::vector<double> values;
  for (const Sample& s : samples_)
    if (s.n_leds >= min_leds) values.push_back(s.nees);
  NeesSummary summary;
  summary.count = values.size();
  if (values.empty()) return summary;
  const double n = static_cast<double>(values.size());
  double sum = 0.0;
  std::size_t above = 0;
  const double one_pose_95 = chiSquareQuantile(0.95, kPoseDegreesOfFreedom);
  for (double v : values) {
    sum += v;
    above += v > one_pose_95;
  }
  summary.mean = sum / n;
  const double dof = kPoseDegreesOfFreedom * n;
  summary.band_low = chiSquareQuantile(0.025, dof) / n;
  summary.band_high = chiSquareQuantile(0.975, dof) / n;
  summary.fraction_above_95 = static_cast<double>(above) / n;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  summary.median = *middle;
  return summary;
}

QJsonObject PoseConsistency::toJson() const {
  QJsonObject json;
  for (int min_leds : {3, 4, 5}) {
    const NeesSummary s = summary(min_leds);
    json.insert(QString::number(min_leds) + "+",
                QJsonObject{{"count", static_cast<qint64>(s.count)},
                            {"mean", s.mean},
                            {"band_low", s.band_low},
                            {"band_high", s.band_high},
                            {"inside_band", s.inside()},
                            {"fraction_above_95", s.fraction_above_95},
                            {"median", s.median}});
  }
  return json;
}

}  // namespace docksight::core
