#pragma once
// The Student's t quantile the error model's bias intervals need, without a statistics library
// (exact for 1 and 2 degrees of freedom, a Cornish-Fisher expansion beyond, within 0.2 % of the
// tables from 3 on). The chi-square quantile is pose_consistency.hpp's (exact, by bisection).
namespace docksight::core {

// z with P(Z <= z) = p for the standard normal, 0 < p < 1 (Acklam's rational approximation
// refined by one Halley step: close to double precision).
double normalQuantile(double p);
// t with P(T <= t) = p, for `dof` > 0 degrees of freedom.
double studentTQuantile(double p, double dof);

}  // namespace docksight::core
