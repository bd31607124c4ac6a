#include "app/gust_ramp.h"

#include <gtest/gtest.h>

#include <cmath>

namespace b747::app {
namespace {

aircraft::Gust sample(double a) {
  aircraft::Gust g;
  g.velocity_b_mps = {std::sin(a), std::cos(3.0 * a), 0.1 * a};
  g.rates_b_radps = {1e-3 * std::cos(a), -2e-3 * a, 5e-4 * std::sin(7.0 * a)};
  return g;
}

void expect_identical(const aircraft::Gust& a, const aircraft::Gust& b) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.velocity_b_mps[i], b.velocity_b_mps[i]) << "velocity " << i;
    EXPECT_EQ(a.rates_b_radps[i], b.rates_b_radps[i]) << "rate " << i;
  }
}

// At the ticks the ramp gives the samples themselves, bit for bit: what the sensors see at t_k
// is what the right-hand side sees there, from either side of the join.
TEST(GustRamp, TickSamplesAreExactAtEveryJoin) {
  GustRamp ramp;
  ramp.hold(0.0, sample(0.0));
  expect_identical(ramp.at(0.0), sample(0.0));
  for (int k = 0; k < 500; ++k) {
    const double t_k = static_cast<double>(k) * 0.01, t_next = static_cast<double>(k + 1) * 0.01;
    ramp.ramp_to(t_next, sample(k + 1.0));
    expect_identical(ramp.at(t_k), sample(k));
    expect_identical(ramp.at(t_next), sample(k + 1.0));
  }
}

TEST(GustRamp, LinearBetweenTheSamples) {
  GustRamp ramp;
  ramp.hold(2.0, sample(1.0));
  ramp.ramp_to(2.01, sample(2.0));
  const aircraft::Gust a = sample(1.0), b = sample(2.0);
  for (const double s : {0.1, 0.25, 0.5, 0.9}) {
    const aircraft::Gust g = ramp.at(2.0 + s * 0.01);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(g.velocity_b_mps[i], a.velocity_b_mps[i] + s * (b.velocity_b_mps[i] - a.velocity_b_mps[i]), 1e-13);
      EXPECT_NEAR(g.rates_b_radps[i], a.rates_b_radps[i] + s * (b.rates_b_radps[i] - a.rates_b_radps[i]), 1e-16);
    }
  }
}

TEST(GustRamp, HeldOutsideTheSegment) {
  GustRamp ramp;
  ramp.hold(0.5, sample(3.0));
  expect_identical(ramp.at(0.0), sample(3.0));
  expect_identical(ramp.at(9.0), sample(3.0));
  ramp.ramp_to(0.51, sample(4.0));
  expect_identical(ramp.at(0.4), sample(3.0));
  expect_identical(ramp.at(0.6), sample(4.0));
}

}  // namespace
}  // namespace b747::app
