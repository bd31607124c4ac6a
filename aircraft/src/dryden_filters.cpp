#include "aircraft/dryden_filters.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace b747::aircraft {

namespace {

// t_n(x) = 1 - exp(-x) sum_{k<n} x^k / k!, n = 1, 2, 3 (regularised incomplete gamma P(n, x)).
// For small x the direct form cancels to O(x^n); the series exp(-x) sum_{k>=n} x^k / k! is
// then used instead, which is accurate to rounding.
std::array<double, 3> exp_tails(double x) {
  if (x >= 1.0) {
    const double e = std::exp(-x);
    return {1.0 - e, 1.0 - e * (1.0 + x), 1.0 - e * (1.0 + x + 0.5 * x * x)};
  }
  const double t1 = x, t2 = x * x / 2.0;
  double term = x * x * x / 6.0;  // x^3 / 3!
  double rest = term;             // sum_{k>=3} x^k / k!
  for (int k = 4; term > 1e-17 * rest; ++k) {
    term *= x / k;
    rest += term;
  }
  const double e = std::exp(-x);
  return {e * (t1 + t2 + rest), e * (t2 + rest), e * rest};
}

}  // namespace

FirstOrderStep first_order_step(double dt_over_tau) {
  const double a = std::exp(-dt_over_tau);
  // 1 - a^2 = -expm1(-2 U), accurate for small U
  return {a, std::sqrt(-std::expm1(-2.0 * dt_over_tau))};
}

SecondOrderStep second_order_step(double dt_over_tau) {
  const double U = dt_over_tau;
  const double a = std::exp(-U);
  // Qd = 2 int_0^U exp(-2u) [[1, u], [u, u^2]] du; with x = 2U the entries are t1, t2/2, t3/2.
  const auto t = exp_tails(2.0 * U);
  const double q11 = t[0], q12 = 0.5 * t[1], q22 = 0.5 * t[2];
  SecondOrderStep s;
  s.a = a;
  s.aU = a * U;
  s.l11 = std::sqrt(q11);
  s.l21 = s.l11 > 0.0 ? q12 / s.l11 : 0.0;
  s.l22 = std::sqrt(std::max(0.0, q22 - s.l21 * s.l21));
  return s;
}

double second_order_output(double x1, double x2) {
  constexpr double sqrt3 = std::numbers::sqrt3;
  constexpr double inv_sqrt2 = 1.0 / std::numbers::sqrt2;
  return (sqrt3 * x1 + (1.0 - sqrt3) * x2) * inv_sqrt2;
}

Eigen::Matrix2d second_order_stationary_covariance() {
  return (Eigen::Matrix2d() << 1.0, 0.5, 0.5, 0.5).finished();
}

LagHoldStep lag_hold_step(double dt_over_tau) {
  const double U = dt_over_tau;
  if (U <= 0.0) return {};  // frozen field: z holds
  const double one_minus_a = -std::expm1(-U);
  // Response at the step end to the ramp y_k + (y_{k+1} - y_k) t/dt: the ramp part weighs
  // 1 - (1 - a)/U = (U + expm1(-U)) / U.
  const double ramp = (U + std::expm1(-U)) / U;
  return {1.0 - one_minus_a, one_minus_a - ramp, ramp};
}

}  // namespace b747::aircraft
