// Chi-square quantiles for the normalised-innovation-squared tests.
#pragma once

namespace b747::fdi {

// P(X <= x) for X ~ chi-square with dof degrees of freedom.
double chi_square_cdf(double x, double dof);

// The x with chi_square_cdf(x, dof) = probability, by bisection (to relative 1e-12).
// Throws std::invalid_argument unless 0 < probability < 1 and dof > 0.
double chi_square_quantile(double probability, double dof);

}  // namespace b747::fdi
