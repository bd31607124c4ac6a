// Table 2 measurement noise and heading unwrapping.
#include "aircraft/sensors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace b747::aircraft {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

Outputs trim_truth() {
  Outputs y;
  y[Output::phi] = 0.02;
  y[Output::theta] = 0.05;
  y[Output::psi] = 1.0;
  y[Output::V_tas] = 92.6;
  y[Output::alpha] = 0.09;
  y[Output::beta] = -0.001;
  y[Output::h] = 980.0;
  return y;
}

TEST(Sensors, Table2SigmasAreThePapersValuesInSI) {
  // Table 2: 1.73e-4 deg (phi, theta, psi), 0.1 m/s, 1.73e-3 deg (alpha, beta), 0.1 m.
  const std::array<double, kNumOutputs> expected = {1.73e-4 * kDeg, 1.73e-4 * kDeg,
                                                    1.73e-4 * kDeg, 0.1,
                                                    1.73e-3 * kDeg, 1.73e-3 * kDeg, 0.1};
  for (std::size_t i = 0; i < kNumOutputs; ++i) {
    EXPECT_NEAR(kTable2NoiseSigma[i], expected[i], 1e-15 * expected[i]) << i;
  }
}

TEST(Sensors, NoiseOffIsExactPassThrough) {
  SensorModel s(SensorParams{false, 1.0}, 9);
  Outputs y = trim_truth();
  for (int k = 0; k < 100; ++k) {
    y[Output::psi] = -kPi + 0.05 * k;  // stays inside (-pi, pi]: nothing to unwrap
    y[Output::h] = 980.0 + k;
    const Outputs m = s.measure(y);
    EXPECT_EQ(m.values, y.values);
  }
}

class SensorNoise : public ::testing::TestWithParam<double> {};

// Sample mean, sigma and lag-1 correlation over N samples; tolerances are four standard
// errors: mean sigma/sqrt(N), sigma sigma/sqrt(2N), correlation 1/sqrt(N).
TEST_P(SensorNoise, StatisticsMatchTable2TimesScale) {
  const double scale = GetParam();
  SensorModel s(SensorParams{true, scale}, 2024);
  const Outputs y = trim_truth();
  const int n = 200'000;
  std::array<double, kNumOutputs> sum{}, sum_sq{}, sum_lag{}, prev{};
  for (int k = 0; k < n; ++k) {
    const Outputs m = s.measure(y);
    for (std::size_t i = 0; i < kNumOutputs; ++i) {
      const double e = m.values[i] - y.values[i];
      sum[i] += e;
      sum_sq[i] += e * e;
      if (k > 0) sum_lag[i] += e * prev[i];
      prev[i] = e;
    }
  }
  for (std::size_t i = 0; i < kNumOutputs; ++i) {
    const double sigma = scale * kTable2NoiseSigma[i];
    EXPECT_NEAR(sum[i] / n, 0.0, 4 * sigma / std::sqrt(n)) << i;
    EXPECT_NEAR(std::sqrt(sum_sq[i] / n) / sigma, 1.0, 4 / std::sqrt(2.0 * n)) << i;
    EXPECT_NEAR(sum_lag[i] / sum_sq[i], 0.0, 4 / std::sqrt(1.0 * n)) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Scales, SensorNoise, ::testing::Values(1.0, 25.0));

TEST(Sensors, ZeroScaleIsExactPassThrough) {
  SensorModel s(SensorParams{true, 0.0}, 3);
  const Outputs y = trim_truth();
  EXPECT_EQ(s.measure(y).values, y.values);
}

double wrap(double a) { return std::remainder(a, 2 * kPi); }  // into [-pi, pi]

TEST(Sensors, HeadingIsUnwrappedThroughTurns) {
  SensorModel s(SensorParams{false, 1.0}, 1);
  Outputs y = trim_truth();
  // 180 -> 300 deg (crosses +-180), then on through 359 -> 1 deg, three turns in all, then back
  // the other way to -400 deg: 0.5 deg per tick.
  std::vector<double> path;
  for (double d = 170; d <= 1250; d += 0.5) path.push_back(d);
  for (double d = 1250; d >= -400; d -= 0.5) path.push_back(d);
  double previous = 0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    y[Output::psi] = wrap(path[k] * kDeg);
    const double measured = s.measure(y)[Output::psi];
    EXPECT_NEAR(measured, path[k] * kDeg, 1e-12) << path[k];
    if (k > 0) {
      EXPECT_LE(std::abs(measured - previous), 0.5 * kDeg + 1e-12);
    }
    previous = measured;
  }
}

TEST(Sensors, ContinuousHeadingInputPassesUnchanged) {
  SensorModel s(SensorParams{false, 1.0}, 1);
  Outputs y = trim_truth();
  for (double d = 0; d < 1000; d += 0.7) {
    y[Output::psi] = d * kDeg;
    EXPECT_EQ(s.measure(y)[Output::psi], d * kDeg);
  }
}

TEST(Sensors, NoiseRidesOnTheUnwrappedHeading) {
  SensorModel s(SensorParams{true, 1000.0}, 11);  // sigma_psi = 0.173 deg
  Outputs y = trim_truth();
  double sum_sq = 0;
  int n = 0;
  for (double d = 150; d <= 600; d += 0.25, ++n) {
    y[Output::psi] = wrap(d * kDeg);
    const double e = s.measure(y)[Output::psi] - d * kDeg;
    sum_sq += e * e;
  }
  EXPECT_NEAR(std::sqrt(sum_sq / n) / (1000.0 * kTable2NoiseSigma[index(Output::psi)]), 1.0,
              4 / std::sqrt(2.0 * n));
}

TEST(Sensors, SameSeedIsBitIdenticalResetReplaysOtherSeedsDiffer) {
  SensorModel a(SensorParams{true, 1.0}, 77), b(SensorParams{true, 1.0}, 77),
      c(SensorParams{true, 1.0}, 78);
  const Outputs y = trim_truth();
  std::vector<Outputs> first;
  int same_as_c = 0;
  for (int k = 0; k < 1000; ++k) {
    const Outputs ma = a.measure(y);
    ASSERT_EQ(ma.values, b.measure(y).values);
    same_as_c += ma.values == c.measure(y).values;
    first.push_back(ma);
  }
  EXPECT_EQ(same_as_c, 0);
  a.reset();
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(a.measure(y).values, first[k].values);
}

}  // namespace
}  // namespace b747::aircraft
