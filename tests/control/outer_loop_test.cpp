#include "control/outer_loop.h"

#include <gtest/gtest.h>

#include <cmath>

namespace b747::control {
namespace {

OuterLoopParams params() {
  return {.kp_theta = -0.002, .ki_theta = -0.0001, .kd_theta = -0.01, .gamma_min_rad = -0.1,
          .gamma_max_rad = 0.1, .kp_phi = -1.0, .ki_phi = -0.01, .kd_phi = 0.0, .phi_max_rad = 0.44};
}

TEST(OuterLoop, PaperSignsClimbWhenLowAndTurnRightTowardAHeadingToTheRight) {
  OuterLoop loop(params());
  const OuterLoopCommand c = loop.step(0.1, 970.0, 980.0, 3.0, 3.1, 0.05, 92.6);
  EXPECT_NEAR(c.theta_ref_rad, 0.05 + 0.002 * 10.0 + 0.0001 * 10.0 * 0.1, 1e-12);  // eq. 1, first step no D
  EXPECT_NEAR(c.phi_ref_rad, 0.1 + 0.01 * 0.1 * 0.1, 1e-12);                       // eq. 2
  EXPECT_DOUBLE_EQ(c.V_tas_ref_mps, 92.6);
}

TEST(OuterLoop, LimitsBoundFlightPathAndBankAndTheAlphaTermRidesOnTop) {
  OuterLoop loop(params());
  OuterLoopCommand c{};
  for (int k = 0; k < 600; ++k) c = loop.step(0.1, 980.0, 100.0, 0.0, 2.0, 0.08, 92.6);
  EXPECT_DOUBLE_EQ(c.theta_ref_rad, 0.08 - 0.1);
  EXPECT_DOUBLE_EQ(c.phi_ref_rad, 0.44);
  // anti-windup: once at the new altitude and heading the commands leave their limits at once
  c = loop.step(0.1, 100.0, 100.0, 2.0, 2.0, 0.08, 92.6);
  EXPECT_GT(c.theta_ref_rad, 0.08 - 0.1);
  EXPECT_LT(c.phi_ref_rad, 0.44);
}

TEST(OuterLoop, AlphaLowPassFollowsAStepExponentiallyFromTheFirstSample) {
  OuterLoopParams p = params();
  p.kp_theta = p.ki_theta = p.kd_theta = 0.0;
  p.alpha_filter_s = 2.0;
  OuterLoop loop(p);
  EXPECT_DOUBLE_EQ(loop.step(0.1, 980.0, 980.0, 0.0, 0.0, 0.05, 92.6).theta_ref_rad, 0.05);
  double theta_ref = 0;
  for (int k = 1; k <= 20; ++k) theta_ref = loop.step(0.1, 980.0, 980.0, 0.0, 0.0, 0.08, 92.6).theta_ref_rad;
  EXPECT_NEAR(theta_ref, 0.08 - 0.03 * std::exp(-2.0 / 2.0), 1e-12);  // 2 s = one time constant
  loop.reset();
  EXPECT_DOUBLE_EQ(loop.step(0.1, 980.0, 980.0, 0.0, 0.0, 0.02, 92.6).theta_ref_rad, 0.02);
}

TEST(OuterLoop, AltitudeIntegratorWaitsForTheCaptureWithinItsBand) {
  OuterLoopParams p = params();
  p.kd_theta = 0.0;
  p.h_integration_band_m = 25.0;
  OuterLoop loop(p);
  // 40 m above the reference, inside the flight-path limit: no integral builds up on the way in
  double theta_ref = 0;
  for (int k = 0; k < 100; ++k) theta_ref = loop.step(0.1, 140.0, 100.0, 0.0, 0.0, 0.0, 92.6).theta_ref_rad;
  EXPECT_NEAR(theta_ref, -0.002 * 40.0 - 0.0001 * 40.0 * 0.1, 1e-15);
  // 10 m above: eq. 1 integrates again
  for (int k = 0; k < 100; ++k) theta_ref = loop.step(0.1, 110.0, 100.0, 0.0, 0.0, 0.0, 92.6).theta_ref_rad;
  EXPECT_NEAR(theta_ref, -0.002 * 10.0 - 0.0001 * 10.0 * 0.1 * 100, 1e-12);
}

// The filter acts on eq. 1's D term only: a steady 2 m/s climb reaches it as 2 (1 − a^k) m/s
// after k differences, a = exp(−dt/τ); eq. 2's D term sees its raw difference.
TEST(OuterLoop, AltitudeRateLowPassActsOnEquationOnesDerivativeTermOnly) {
  OuterLoopParams p = params();
  p.kp_theta = p.ki_theta = 0.0;
  p.kd_phi = -0.5;
  p.h_derivative_filter_s = 1.0;
  OuterLoop filtered(p);
  p.h_derivative_filter_s = 0.0;
  OuterLoop raw(p);
  const double dt = 0.1, a = std::exp(-dt / 1.0);
  for (int k = 0; k <= 10; ++k) {
    const double h = 980.0 + 2.0 * dt * k, psi = 0.01 * k;
    const OuterLoopCommand f = filtered.step(dt, h, 980.0, psi, 0.0, 0.0, 92.6);
    const OuterLoopCommand r = raw.step(dt, h, 980.0, psi, 0.0, 0.0, 92.6);
    // e = h − h_ref grows at 2 m/s: θ_ref is k_d · 2 (1 − a^k)
    EXPECT_NEAR(f.theta_ref_rad, -0.01 * 2.0 * (1.0 - std::pow(a, k)), 1e-12) << k;
    EXPECT_DOUBLE_EQ(f.phi_ref_rad, r.phi_ref_rad) << k;
  }
}

}  // namespace
}  // namespace b747::control
