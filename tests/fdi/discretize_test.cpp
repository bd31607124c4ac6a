#include "fdi/discretize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace b747::fdi {
namespace {

TEST(Discretize, ScalarLagMatchesAnalyticZoh) {
  const double a = -2, b = 3, dt = 0.1;
  const DiscreteSystem d =
      discretize_zoh(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b), dt);
  EXPECT_NEAR(d.A(0, 0), std::exp(a * dt), 1e-15);
  EXPECT_NEAR(d.B(0, 0), b * (std::exp(a * dt) - 1) / a, 1e-15);
}

TEST(Discretize, DoubleIntegratorMatchesAnalyticZohAndVanLoan) {
  const double dt = 0.1, q = 2.5;
  Eigen::MatrixXd Ac(2, 2), Bc(2, 1), Qc = Eigen::MatrixXd::Zero(2, 2);
  Ac << 0, 1, 0, 0;
  Bc << 0, 1;
  Qc(1, 1) = q;
  const DiscreteSystem d = discretize_zoh(Ac, Bc, dt);
  Eigen::MatrixXd A(2, 2), B(2, 1), Qd(2, 2);
  A << 1, dt, 0, 1;
  B << dt * dt / 2, dt;
  Qd << q * dt * dt * dt / 3, q * dt * dt / 2, q * dt * dt / 2, q * dt;
  EXPECT_LT((d.A - A).norm(), 1e-15);
  EXPECT_LT((d.B - B).norm(), 1e-15);
  EXPECT_LT((discretize_noise(Ac, Qc, dt) - Qd).norm(), 1e-14);
}

TEST(Discretize, ScalarNoiseMatchesAnalyticIntegral) {
  const double a = -1.5, qc = 0.7, dt = 0.1;
  const Eigen::MatrixXd Qd =
      discretize_noise(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, qc), dt);
  EXPECT_NEAR(Qd(0, 0), qc * (std::exp(2 * a * dt) - 1) / (2 * a), 1e-15);
}

TEST(Discretize, RejectsBadShapes) {
  EXPECT_THROW(discretize_zoh(Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Zero(2, 1), 0.1),
               std::invalid_argument);
  EXPECT_THROW(discretize_zoh(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(2, 1), 0.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace b747::fdi
