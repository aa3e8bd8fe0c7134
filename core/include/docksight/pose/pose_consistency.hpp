#pragma once
// Is the pose covariance honest? The normalised estimation error squared (NEES) of a pose,
// e^T P^-1 e with e = estimate - truth in (xi, mu, nu, roll, pitch, yaw) and P the solver's
// covariance, follows a chi-square distribution with 6 degrees of freedom when P is right.
// Over N poses the mean NEES times N is chi-square with 6N degrees of freedom, which gives the
// 95 % band the mean must fall in: below it the covariance is pessimistic (a controller would
// distrust good poses), above it optimistic (it would trust bad ones).
#include <cstddef>
#include <vector>

#include <QJsonObject>

#include "docksight/pose.hpp"
#include "docksight/pose_solution.hpp"

namespace docksight::core {

inline constexpr int kPoseDegreesOfFreedom = 6;

// The chi-square distribution with `degrees_of_freedom`: its CDF at `x`, and the quantile at
// `probability` (0..1) by bisection on the CDF, accurate to 1e-10 relative.
double chiSquareCdf(double x, double degrees_of_freedom);
double chiSquareQuantile(double probability, double degrees_of_freedom);

// The NEES of one pose, or a negative value when the solution has no usable covariance (none,
// not finite, not positive definite) or either pose is not finite.
double poseNees(const Pose& truth, const PoseSolution& estimate);

struct NeesSummary final {
  std::size_t count = 0;               // poses with a usable covariance
  double mean = 0.0;                   // mean NEES; 6 when the covariance is honest
  double band_low = 0.0;               // 95 % two-sided band of the mean for this count
  double band_high = 0.0;
  double fraction_above_95 = 0.0;      // share of poses above the one-pose 95 % point (expected 0.05)
  double median = 0.0;
  bool inside() const { return count > 0 && mean >= band_low && mean <= band_high; }
};

class PoseConsistency final {
 public:
  // One frame: adds the pose when it is a valid full pose with a covariance.
  void add(const Pose& truth, const PoseSolution& estimate);
  // Every pose with at least `min_leds` LEDs.
  NeesSummary summary(int min_leds = 3) const;
  // {"3+": {...}, "4+": {...}, "5+": {...}} with count, mean, band, fraction above, median.
  QJsonObject toJson() const;

 private:
  struct Sample final {
    double nees = 0.0;
    int n_leds = 0;
  };
  std::vector<Sample> samples_;
};

}  // namespace docksight::core
