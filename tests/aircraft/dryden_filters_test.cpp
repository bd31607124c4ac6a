// The closed-form discretisations against Van Loan's method evaluated with a general matrix
// exponential, and against their own exact properties (stationarity, unit variance).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "aircraft/dryden_filters.h"

namespace b747::aircraft {
namespace {

// Continuous unit-variance cascade with time constant tau (dryden_filters.h), input unit
// white noise: dx1 = (-x1 + sqrt(2 tau) eta)/tau, dx2 = (x1 - x2)/tau.
struct VanLoan {
  Eigen::Matrix2d Phi, Qd;
};
VanLoan van_loan(double tau, double dt) {
  Eigen::Matrix2d A;
  A << -1 / tau, 0, 1 / tau, -1 / tau;
  Eigen::Vector2d B(std::sqrt(2 * tau) / tau, 0);
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.topLeftCorner<2, 2>() = -A;
  M.topRightCorner<2, 2>() = B * B.transpose();
  M.bottomRightCorner<2, 2>() = A.transpose();
  const Eigen::Matrix4d F = (M * dt).exp();
  VanLoan r;
  r.Phi = F.bottomRightCorner<2, 2>().transpose();
  r.Qd = r.Phi * F.topRightCorner<2, 2>();
  return r;
}

class SecondOrderStepTest : public ::testing::TestWithParam<double> {};

TEST_P(SecondOrderStepTest, MatchesVanLoan) {
  const double dt = 0.01;
  const double tau = dt / GetParam();
  const SecondOrderStep s = second_order_step(GetParam());
  const VanLoan ref = van_loan(tau, dt);
  Eigen::Matrix2d Phi;
  Phi << s.a, 0, s.aU, s.a;
  Eigen::Matrix2d L;
  L << s.l11, 0, s.l21, s.l22;
  const Eigen::Matrix2d Qd = L * L.transpose();
  EXPECT_LT((Phi - ref.Phi).norm(), 1e-13);
  // Relative to the entry sizes, which go as U, U^2, U^3 for small U.
  EXPECT_NEAR(Qd(0, 0) / ref.Qd(0, 0), 1.0, 1e-9);
  EXPECT_NEAR(Qd(1, 0) / ref.Qd(1, 0), 1.0, 1e-9);
  EXPECT_NEAR(Qd(1, 1) / ref.Qd(1, 1), 1.0, 1e-7);
}

TEST_P(SecondOrderStepTest, StationaryCovarianceIsAFixedPoint) {
  const SecondOrderStep s = second_order_step(GetParam());
  Eigen::Matrix2d Phi;
  Phi << s.a, 0, s.aU, s.a;
  Eigen::Matrix2d L;
  L << s.l11, 0, s.l21, s.l22;
  const Eigen::Matrix2d P = second_order_stationary_covariance();
  EXPECT_LT((Phi * P * Phi.transpose() + L * L.transpose() - P).norm(), 1e-14);
}

// dt/tau from a tiny value (tau = 1 h) through the 100 Hz scenario (0.0017) to a coarse step.
INSTANTIATE_TEST_SUITE_P(StepRatios, SecondOrderStepTest,
                         ::testing::Values(2.8e-6, 1.7e-3, 9.3e-3, 0.05, 0.4, 0.999, 1.0, 3.0));

TEST(SecondOrderOutput, HasUnitVarianceAndTheDrydenShape) {
  const Eigen::Vector2d c(std::numbers::sqrt3 / std::numbers::sqrt2,
                          (1 - std::numbers::sqrt3) / std::numbers::sqrt2);
  EXPECT_NEAR(c.dot(second_order_stationary_covariance() * c), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(second_order_output(1.0, 0.0), c[0]);
  EXPECT_DOUBLE_EQ(second_order_output(0.0, 1.0), c[1]);
}

TEST(FirstOrderStep, ExactGaussMarkov) {
  for (const double U : {1e-7, 0.0017, 0.5, 4.0}) {
    const FirstOrderStep s = first_order_step(U);
    EXPECT_DOUBLE_EQ(s.a, std::exp(-U));
    EXPECT_NEAR(s.a * s.a + s.b * s.b, 1.0, 1e-15);  // stationary unit variance
    EXPECT_NEAR(s.b / std::sqrt(2 * U), 1.0, U);      // Euler's sqrt(2 dt/tau) to first order
  }
}

// Exact solution of tau dz/dt = y(t) - z for y linear over the step.
TEST(LagHoldStep, ExactForRampInputs) {
  const double dt = 0.01;
  for (const double tau : {0.05, 0.62, 0.82, 100.0}) {
    const LagHoldStep s = lag_hold_step(dt / tau);
    const double z0 = 0.3, y0 = -1.2, y1 = 2.5;
    const double slope = (y1 - y0) / dt;
    // z(t) = y(t) - slope tau + (z0 - y0 + slope tau) exp(-t/tau)
    const double z_exact = y1 - slope * tau + (z0 - y0 + slope * tau) * std::exp(-dt / tau);
    EXPECT_NEAR(s.a * z0 + s.b0 * y0 + s.b1 * y1, z_exact, 1e-12 * std::abs(slope * tau));
    EXPECT_NEAR(s.a + s.b0 + s.b1, 1.0, 1e-15);
  }
}

}  // namespace
}  // namespace b747::aircraft
