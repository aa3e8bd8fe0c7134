#include "chi_square.hpp"

#include <algorithm>
#include <cmath>

namespace docksight::plugins::kalman {

namespace {

bool usableDegrees(int k) { return k > 0 && k % 2 == 0; }

}  // namespace

std::optional<double> chiSquareCdf(double x, int k) {
  if (!usableDegrees(k) || std::isnan(x)) return std::nullopt;
  if (x <= 0.0) return 0.0;
  // Each term in logs: (x/2)^i / i! e^(-x/2) underflows for large x while the sum does not.
  const double half = 0.5 * x;
  const double log_half = std::log(half);
  double survival = 0.0;
  for (int i = 0; i < k / 2; ++i) survival += std::exp(i * log_half - half - std::lgamma(i + 1.0));
  return std::clamp(1.0 - survival, 0.0, 1.0);
}

std::optional<double> chiSquareQuantile(double probability, int k) {
  if (!usableDegrees(k) || !(probability > 0.0 && probability < 1.0)) return std::nullopt;
  // The CDF rises monotonically: bracket the point, then bisect to double precision.
  double low = 0.0;
  double high = 2.0 * k + 10.0;
  while (*chiSquareCdf(high, k) < probability) {
    low = high;
    high *= 2.0;
  }
  for (int i = 0; i < 200 && high - low > 1e-12 * high; ++i) {
    const double mid = 0.5 * (low + high);
    if (*chiSquareCdf(mid, k) < probability) low = mid;
    else high = mid;
  }
  return 0.5 * (low + high);
}

}  // namespace docksight::plugins::kalman
