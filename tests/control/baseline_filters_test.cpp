// The rate filter and the washout against the continuous filters they discretise.
#include "control/baseline_filters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace b747::control {
namespace {

constexpr double kDt = 0.1;

TEST(RateFilter, AtRestOnAConstantAndExactOnARamp) {
  RateFilter f(0.3);
  f.reset(2.0);
  for (int k = 0; k < 10; ++k) EXPECT_DOUBLE_EQ(f.step(2.0, kDt), 0.0);
  // x = 2 + 0.5 t: the Tustin filter's steady state is the slope, without lag error
  for (int k = 1; k <= 100; ++k) f.step(2.0 + 0.5 * k * kDt, kDt);
  EXPECT_NEAR(f.value(), 0.5, 1e-12);
}

TEST(RateFilter, FollowsTheContinuousRampResponse) {
  // s/(tau s + 1) on a unit ramp from rest: y = 1 - exp(-t/tau)
  const double tau = 1.0;
  RateFilter f(tau);
  f.reset(0.0);
  double worst = 0;
  for (int k = 1; k <= 50; ++k) {
    const double t = k * kDt;
    worst = std::max(worst, std::abs(f.step(t, kDt) - (1.0 - std::exp(-t / tau))));
  }
  EXPECT_LT(worst, 0.01);  // Tustin is second-order accurate: T/tau = 0.1
}

TEST(Washout, PassesAStepAndDecaysItWithItsTimeConstant) {
  const double tau = 3.0;
  Washout w(tau);
  w.reset(0.0);
  double worst = 0;
  for (int k = 0; k < 300; ++k) {  // unit step at k = 0: y = exp(-t/tau)
    const double y = w.step(1.0, kDt);
    worst = std::max(worst, std::abs(y - std::exp(-k * kDt / tau)));
  }
  EXPECT_LT(worst, 0.02);
  EXPECT_LT(std::abs(w.value()), 1e-4);  // no DC gain: 30 s = 10 tau later nothing is left
}

TEST(Washout, RejectsANonPositiveTimeConstant) {
  EXPECT_THROW(Washout(0.0), std::invalid_argument);
  EXPECT_THROW(RateFilter(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace b747::control
