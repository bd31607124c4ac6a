// Exact discrete-time equivalents of the Dryden shaping filters driven by continuous unit
// white noise (two-sided PSD 1), over one step dt. Their states are normalised to unit
// stationary variance, so sigma and tau can change every step without a variance transient:
// sigma only scales the output, tau only sets the step coefficients.
// Derivations: docs/turbulence-sensors.md, "Discretisation".
#pragma once

#include <Eigen/Core>

namespace b747::aircraft {

// sqrt(2 tau) / (1 + tau s), unit variance:  x+ = a x + b eta,  a = exp(-dt/tau),
// b = sqrt(1 - a^2). Used for u_g and p_g.
struct FirstOrderStep {
  double a = 1, b = 0;
};
FirstOrderStep first_order_step(double dt_over_tau);

// The v_g / w_g form sqrt(tau) (1 + sqrt3 tau s) / (1 + tau s)^2 as two unit-gain lags in
// cascade: x1 = sqrt(2 tau)/(1 + tau s) eta (variance 1), x2 = x1 / (1 + tau s) (variance 1/2);
// output y = (sqrt3 x1 + (1 - sqrt3) x2) / sqrt2 has unit variance.
//   [x1; x2]+ = Phi [x1; x2] + chol(Qd) [eta1; eta2],   Phi = a [[1, 0], [U, 1]],  U = dt/tau.
struct SecondOrderStep {
  double a = 1, aU = 0;                 // Phi = [[a, 0], [aU, a]]
  double l11 = 0, l21 = 0, l22 = 0;     // lower Cholesky factor of Qd
};
SecondOrderStep second_order_step(double dt_over_tau);
double second_order_output(double x1, double x2);
// Stationary covariance of (x1, x2): [[1, 1/2], [1/2, 1/2]] for every tau.
Eigen::Matrix2d second_order_stationary_covariance();

// Unit-gain lag 1/(1 + tau s) of an input that is linear between samples (first-order hold):
// z+ = a z + b0 y_k + b1 y_{k+1}. Exact for such inputs; used to filter the sampled w_g / v_g
// into the rate gusts q_g / r_g.
struct LagHoldStep {
  double a = 1, b0 = 0, b1 = 0;
};
LagHoldStep lag_hold_step(double dt_over_tau);

}  // namespace b747::aircraft
