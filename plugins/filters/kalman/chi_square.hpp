#pragma once
// The chi-square distribution for an even number of degrees of freedom k, where its survival
// function is a finite Poisson sum, Q(x; k) = exp(-x/2) sum_{i < k/2} (x/2)^i / i!: exact, no
// special-function library. The gate needs k = 6 (a 6-DOF pose); tests of a run's mean NIS
// need 6 N.
#include <optional>

namespace docksight::plugins::kalman {

// P(X <= x) for X ~ chi-square(k); none for odd or non-positive k.
std::optional<double> chiSquareCdf(double x, int degrees_of_freedom);
// The x with P(X <= x) = probability, 0 < probability < 1; none for odd or non-positive k.
std::optional<double> chiSquareQuantile(double probability, int degrees_of_freedom);

}  // namespace docksight::plugins::kalman
