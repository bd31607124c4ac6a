#include "control/pid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace b747::control {
namespace {

TEST(Pid, ProportionalIntegralDerivativeTerms) {
  Pid pid({.kp = 2.0, .ki = 0.5, .kd = 0.1, .out_min = -100, .out_max = 100});
  EXPECT_DOUBLE_EQ(pid.step(1.0, 0.1), 2.0 + 0.5 * 0.1);  // no D on the first step
  // second step: e = 3, ∫e = 0.1 + 0.3, de/dt = 20
  EXPECT_DOUBLE_EQ(pid.step(3.0, 0.1), 6.0 + 0.5 * 0.4 + 0.1 * 20.0);
  EXPECT_DOUBLE_EQ(pid.step(3.0, 0.1, 0.25), 6.0 + 0.5 * 0.7 + 0.25);
}

// The filtered D term against the closed form: a ramp e = c t has de/dt = c from the second
// sample on, so the low-passed rate after k differences is c (1 − a^k), a = exp(−dt/τ).
TEST(Pid, DerivativeFilterIsTheFirstOrderLagOfTheDifference) {
  const double dt = 0.1, tau = 1.0, c = 2.0, a = std::exp(-dt / tau);
  Pid pid({.kp = 0.0, .ki = 0.0, .kd = 1.0, .out_min = -100, .out_max = 100, .derivative_filter_s = tau});
  EXPECT_DOUBLE_EQ(pid.step(0.0, dt), 0.0);
  for (int k = 1; k <= 30; ++k) EXPECT_NEAR(pid.step(c * k * dt, dt), c * (1 - std::pow(a, k)), 1e-12) << k;
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.step(5.0, dt), 0.0);  // the filter's memory is cleared too
  EXPECT_NEAR(pid.step(5.0 + c * dt, dt), c * (1 - a), 1e-12);
}

TEST(Pid, AntiWindupHoldsTheIntegratorWhileSaturated) {
  Pid pid({.kp = 1.0, .ki = 1.0, .kd = 0.0, .out_min = -1.0, .out_max = 1.0});
  for (int k = 0; k < 100; ++k) EXPECT_DOUBLE_EQ(pid.step(5.0, 0.1), 1.0);
  EXPECT_TRUE(pid.saturated());
  EXPECT_LT(pid.integral(), 1.0);  // it would be 50 without anti-windup
  // a reversed error leaves saturation at once instead of unwinding 50 s of integral
  EXPECT_LT(pid.step(-0.5, 0.1), 0.5);
}

TEST(Pid, IntegrationBandLeavesTheIntegratorToSmallErrors) {
  Pid pid({.kp = 0.0, .ki = 1.0, .kd = 0.0, .out_min = -100, .out_max = 100, .integration_band = 2.0});
  for (int k = 0; k < 10; ++k) EXPECT_DOUBLE_EQ(pid.step(5.0, 0.1), 0.5);  // this step's ∫ only
  EXPECT_DOUBLE_EQ(pid.integral(), 0.0);
  EXPECT_DOUBLE_EQ(pid.step(-2.0, 0.1), -0.2);  // on the band's edge it integrates
  EXPECT_DOUBLE_EQ(pid.step(1.0, 0.1), -0.2 + 0.1);
  EXPECT_DOUBLE_EQ(pid.integral(), -0.1);
}

TEST(Pid, ResetClearsMemory) {
  Pid pid({.kp = 0.0, .ki = 1.0, .kd = 1.0, .out_min = -10, .out_max = 10});
  pid.step(1.0, 1.0);
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.integral(), 0.0);
  EXPECT_DOUBLE_EQ(pid.step(2.0, 1.0), 2.0);  // integral only: no derivative after reset
}

}  // namespace
}  // namespace b747::control
