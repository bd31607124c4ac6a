// DenseQp on hand-made cases: closed forms, degenerate and zero rows, infeasibility, failures,
// iteration caps, warm-start corner cases, invariances and misuse.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "control/qp.h"
#include "qp_test_problems.h"

namespace b747::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using qp_test::kInf;
using qp_test::kkt_residuals;
using qp_test::Qp;
using qp_test::Random;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

QpStatus solve(DenseQp& solver, const Qp& qp) { return solver.solve(qp.H, qp.g, qp.A, qp.b); }

double max_abs_diff(const VectorXd& a, const VectorXd& b) { return (a - b).lpNorm<Eigen::Infinity>(); }

Qp two_dimensional_example() {
  // min ½‖x‖² − 2x₁ − 2x₂  s.t.  x₁ + x₂ ≤ 2,  x₁ ≤ 0.5:  x = (0.5, 1.5), λ = (0.5, 1).
  Qp qp;
  qp.H = MatrixXd::Identity(2, 2);
  qp.g = VectorXd::Constant(2, -2.0);
  qp.A.resize(2, 2);
  qp.A << 1, 1, 1, 0;
  qp.b.resize(2);
  qp.b << 2, 0.5;
  return qp;
}

TEST(QpCases, ClosedFormTwoDimensionalExample) {
  const Qp qp = two_dimensional_example();
  DenseQp solver(2, 2);
  ASSERT_EQ(solve(solver, qp), QpStatus::solved);
  EXPECT_NEAR(solver.solution()(0), 0.5, 1e-14);
  EXPECT_NEAR(solver.solution()(1), 1.5, 1e-14);
  EXPECT_NEAR(solver.multipliers()(0), 0.5, 1e-14);
  EXPECT_NEAR(solver.multipliers()(1), 1.0, 1e-14);
  EXPECT_EQ(solver.active_set_size(), 2);
  EXPECT_EQ(solver.active_set().size(), 2u);
}

TEST(QpCases, UnconstrainedEqualsNewtonStep) {
  Random random(1);
  const Qp qp = qp_test::random_feasible_qp(random, 35, 300);
  const VectorXd newton = -qp.H.ldlt().solve(qp.g);
  {
    DenseQp solver(35, 0);
    ASSERT_EQ(solver.solve(qp.H, qp.g, MatrixXd(0, 35), VectorXd(0)), QpStatus::solved);
    EXPECT_LE(max_abs_diff(solver.solution(), newton), 1e-12 * (1 + newton.norm()));
    EXPECT_EQ(solver.iterations(), 0);
    EXPECT_EQ(solver.active_set_size(), 0);
  }
  {  // every row switched off with b = +∞, even rows that are not finite
    MatrixXd A = qp.A;
    A(0, 0) = kNaN;
    DenseQp solver(35, 300);
    ASSERT_EQ(solver.solve(qp.H, qp.g, A, VectorXd::Constant(300, kInf)), QpStatus::solved);
    EXPECT_LE(max_abs_diff(solver.solution(), newton), 1e-12 * (1 + newton.norm()));
    EXPECT_EQ(solver.multipliers().cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(QpCases, DuplicateAndParallelRowsGiveTheSameMinimiser) {
  Random random(2);
  const Qp base = qp_test::random_feasible_qp(random, 20, 120);
  DenseQp reference(20, 120);
  ASSERT_EQ(solve(reference, base), QpStatus::solved);
  ASSERT_GE(reference.active_set_size(), 3);

  // Append, for every active row: an exact copy, a copy scaled by 3, and a looser parallel row.
  const int extra = 3 * reference.active_set_size();
  Qp qp = base;
  qp.A.conservativeResize(120 + extra, Eigen::NoChange);
  qp.b.conservativeResize(120 + extra);
  int row = 120;
  for (const int i : reference.active_set()) {
    qp.A.row(row) = base.A.row(i);
    qp.b(row++) = base.b(i);
    qp.A.row(row) = 3.0 * base.A.row(i);
    qp.b(row++) = 3.0 * base.b(i);
    qp.A.row(row) = base.A.row(i);
    qp.b(row++) = base.b(i) + 0.1;
  }
  DenseQp solver(20, 120 + extra);
  ASSERT_EQ(solve(solver, qp), QpStatus::solved);
  EXPECT_LE(max_abs_diff(solver.solution(), reference.solution()), 1e-10);
  EXPECT_LE(kkt_residuals(qp, solver.solution(), solver.multipliers()).max(), 1e-9);
}

TEST(QpCases, EqualityAsTwoOppositeRows) {
  // x₁ = 0.3 as x₁ ≤ 0.3 and −x₁ ≤ −0.3, on top of the two-dimensional example.
  Qp qp = two_dimensional_example();
  qp.A.conservativeResize(4, Eigen::NoChange);
  qp.b.conservativeResize(4);
  qp.A.row(2) << 1, 0;
  qp.A.row(3) << -1, 0;
  qp.b(2) = 0.3;
  qp.b(3) = -0.3;
  DenseQp solver(2, 4);
  ASSERT_EQ(solve(solver, qp), QpStatus::solved);
  EXPECT_NEAR(solver.solution()(0), 0.3, 1e-14);
  EXPECT_NEAR(solver.solution()(1), 1.7, 1e-14);
  EXPECT_LE(kkt_residuals(qp, solver.solution(), solver.multipliers()).max(), 1e-12);
}

TEST(QpCases, ZeroRows) {
  Qp qp = two_dimensional_example();
  qp.A.conservativeResize(3, Eigen::NoChange);
  qp.b.conservativeResize(3);
  qp.A.row(2).setZero();
  DenseQp solver(2, 3);
  qp.b(2) = 1.0;  // 0 ≤ 1: no constraint at all
  ASSERT_EQ(solve(solver, qp), QpStatus::solved);
  EXPECT_NEAR(solver.solution()(0), 0.5, 1e-14);
  EXPECT_EQ(solver.multipliers()(2), 0.0);
  qp.b(2) = 0.0;  // 0 ≤ 0 holds too
  EXPECT_EQ(solve(solver, qp), QpStatus::solved);
  qp.b(2) = -1.0;  // 0 ≤ −1 cannot hold, whatever x is
  EXPECT_EQ(solve(solver, qp), QpStatus::infeasible);
  qp.A.row(2) << 1e-20, 0;  // a row this much smaller than the others counts as zero
  EXPECT_EQ(solve(solver, qp), QpStatus::infeasible);
}

TEST(QpCases, InfeasibleProblems) {
  {  // x ≤ 1 and x ≥ 2
    Qp qp;
    qp.H = MatrixXd::Identity(1, 1);
    qp.g = VectorXd::Zero(1);
    qp.A.resize(2, 1);
    qp.A << 1, -1;
    qp.b.resize(2);
    qp.b << 1, -2;
    DenseQp solver(1, 2);
    EXPECT_EQ(solve(solver, qp), QpStatus::infeasible);
  }
  {  // three half-planes with an empty intersection: x₁ ≥ 1, x₂ ≥ 1, x₁ + x₂ ≤ 1
    Qp qp;
    qp.H = MatrixXd::Identity(2, 2);
    qp.g = VectorXd::Zero(2);
    qp.A.resize(3, 2);
    qp.A << -1, 0, 0, -1, 1, 1;
    qp.b.resize(3);
    qp.b << -1, -1, 1;
    DenseQp solver(2, 3);
    EXPECT_EQ(solve(solver, qp), QpStatus::infeasible);
  }
  {  // production size with one contradictory pair a x ≤ c, a x ≥ c + 0.01 hidden among rows
    Random random(3);
    Qp qp = qp_test::random_feasible_qp(random, 35, 400);
    qp.A.row(399) = -qp.A.row(17);
    qp.b(399) = -qp.b(17) - 0.01;
    DenseQp solver(35, 400);
    EXPECT_EQ(solve(solver, qp), QpStatus::infeasible);
    qp.b(399) = -qp.b(17) + 1.0;  // now a slab that holds the generator's feasible point
    ASSERT_EQ(solve(solver, qp), QpStatus::solved);
    EXPECT_LE(kkt_residuals(qp, solver.solution(), solver.multipliers()).max(), 1e-9);
  }
  {  // b = −∞ on a nonzero row
    Qp qp = two_dimensional_example();
    qp.b(1) = -kInf;
    DenseQp solver(2, 2);
    EXPECT_EQ(solve(solver, qp), QpStatus::infeasible);
  }
}

TEST(QpCases, NumericalFailures) {
  const Qp good = two_dimensional_example();
  DenseQp solver(2, 2);
  Qp qp = good;
  qp.H(1, 1) = -1.0;  // indefinite
  EXPECT_EQ(solve(solver, qp), QpStatus::numerical_failure);
  qp = good;
  qp.H.setZero();  // singular
  EXPECT_EQ(solve(solver, qp), QpStatus::numerical_failure);
  qp = good;
  qp.H(0, 1) = qp.H(1, 0) = kNaN;
  EXPECT_EQ(solve(solver, qp), QpStatus::numerical_failure);
  qp = good;
  qp.g(0) = kNaN;
  EXPECT_EQ(solve(solver, qp), QpStatus::numerical_failure);
  qp = good;
  qp.b(0) = kNaN;
  EXPECT_EQ(solve(solver, qp), QpStatus::numerical_failure);
  qp = good;
  qp.A(1, 0) = kInf;
  EXPECT_EQ(solve(solver, qp), QpStatus::numerical_failure);
  // none of these touched the (zero) initial solution
  EXPECT_EQ(solver.solution(), VectorXd::Zero(2));
  EXPECT_EQ(solver.active_set_size(), 0);
}

TEST(QpCases, IterationCapReportsAndKeepsTheLastSolution) {
  Random random(4);
  const Qp hard = qp_test::random_feasible_qp(random, 35, 300);
  Qp easy = hard;  // unconstrained: solved without any active-set change
  easy.b.setConstant(kInf);
  DenseQp full(35, 300, {.warm_start = false});
  ASSERT_EQ(solve(full, hard), QpStatus::solved);
  ASSERT_GE(full.iterations(), 4);

  DenseQp capped(35, 300, {.max_iterations = 3, .warm_start = false});
  EXPECT_EQ(solve(capped, hard), QpStatus::max_iterations);
  EXPECT_EQ(capped.iterations(), 3);
  EXPECT_EQ(capped.solution(), VectorXd::Zero(35));  // no intermediate iterate leaks out

  DenseQp exact(35, 300, {.max_iterations = full.iterations(), .warm_start = false});
  ASSERT_EQ(solve(exact, hard), QpStatus::solved);  // exactly enough
  EXPECT_EQ(exact.solution(), full.solution());

  DenseQp tight(35, 300, {.max_iterations = full.iterations() - 1, .warm_start = false});
  ASSERT_EQ(solve(tight, easy), QpStatus::solved);
  const VectorXd easy_solution = tight.solution();
  EXPECT_EQ(solve(tight, hard), QpStatus::max_iterations);
  EXPECT_EQ(tight.solution(), easy_solution);
  EXPECT_EQ(tight.multipliers(), VectorXd::Zero(300));
  EXPECT_EQ(tight.active_set_size(), 0);
}

TEST(QpCases, WarmStartCornerCasesAgreeWithColdStart) {
  Random random(5);
  const Qp base = qp_test::random_feasible_qp(random, 20, 150);  // generic: unique λ
  DenseQp warm(20, 150);
  DenseQp cold(20, 150, {.warm_start = false});
  ASSERT_EQ(solve(warm, base), QpStatus::solved);
  ASSERT_GE(warm.active_set_size(), 3);

  // λ is unique unless rows are duplicated; then both must still satisfy KKT.
  auto expect_same = [&](const Qp& qp, const char* what, bool unique_multipliers = true) {
    ASSERT_EQ(solve(cold, qp), QpStatus::solved) << what;
    ASSERT_EQ(solve(warm, qp), QpStatus::solved) << what;
    EXPECT_LE(max_abs_diff(warm.solution(), cold.solution()), 1e-10) << what;
    if (unique_multipliers) {
      EXPECT_LE(max_abs_diff(warm.multipliers(), cold.multipliers()), 1e-9) << what;
    }
    EXPECT_LE(kkt_residuals(qp, warm.solution(), warm.multipliers()).max(), 1e-9) << what;
    EXPECT_LE(kkt_residuals(qp, cold.solution(), cold.multipliers()).max(), 1e-9) << what;
  };
  expect_same(base, "same problem again");
  EXPECT_EQ(warm.iterations(), 0);  // the previous active set is already optimal

  Qp qp = base;
  for (const int i : warm.active_set()) qp.b(i) = kInf;  // the previous active rows vanish
  expect_same(qp, "active rows removed");
  solve(warm, base);
  qp = base;
  qp.g = -base.g;  // the old multipliers turn negative: the warm set must be pruned
  expect_same(qp, "gradient reversed");
  solve(warm, base);
  qp = base;
  for (const int i : warm.active_set()) {  // the previous active rows become 0·x ≤ 1
    qp.A.row(i).setZero();
    qp.b(i) = 1.0;
  }
  expect_same(qp, "active rows zeroed");
  solve(warm, base);
  qp = base;
  for (const int i : warm.active_set()) {  // tiny rather than zero: caught after the warm load
    qp.A.row(i) *= 1e-20;
    qp.b(i) = 1.0;
  }
  expect_same(qp, "active rows made negligible");
  solve(warm, base);
  qp = base;
  const int first_active = warm.active_set()[0];
  qp.A.row(warm.active_set()[1]) = 2.0 * base.A.row(first_active);  // dependent warm rows
  qp.b(warm.active_set()[1]) = 2.0 * base.b(first_active);
  expect_same(qp, "warm rows made dependent", false);

  solve(warm, base);
  warm.clear_warm_start();
  ASSERT_EQ(solve(warm, base), QpStatus::solved);
  ASSERT_EQ(solve(cold, base), QpStatus::solved);
  EXPECT_EQ(warm.iterations(), cold.iterations());
  EXPECT_EQ(warm.solution(), cold.solution());  // same arithmetic: bit-identical
}

TEST(QpCases, WarmRowThatBecomesNegligibleFallsBackToColdStart) {
  // min ½x² − x with x ≤ 0.5 (active) and x ≤ 10; then the first row shrinks to 10⁻¹⁵ of the
  // largest row, below the zero-row threshold, so it no longer counts and x = 1.
  Qp qp;
  qp.H = MatrixXd::Identity(1, 1);
  qp.g = VectorXd::Constant(1, -1.0);
  qp.A = MatrixXd::Ones(2, 1);
  qp.b.resize(2);
  qp.b << 0.5, 10.0;
  DenseQp warm(1, 2);
  ASSERT_EQ(solve(warm, qp), QpStatus::solved);
  ASSERT_EQ(warm.active_set_size(), 1);
  EXPECT_DOUBLE_EQ(warm.solution()(0), 0.5);
  qp.A(0, 0) = 1e-15;
  qp.b(0) = 0.5e-15;
  ASSERT_EQ(solve(warm, qp), QpStatus::solved);
  EXPECT_DOUBLE_EQ(warm.solution()(0), 1.0);
  EXPECT_EQ(warm.active_set_size(), 0);
  EXPECT_EQ(warm.multipliers(), VectorXd::Zero(2));
}

TEST(QpCases, RowOrderAndRowScaleDoNotMatter) {
  Random random(6);
  const Qp qp = qp_test::random_feasible_qp(random, 35, 200);
  DenseQp solver(35, 200);
  ASSERT_EQ(solve(solver, qp), QpStatus::solved);

  Qp permuted = qp;
  Qp scaled = qp;
  for (int i = 0; i < 200; ++i) {
    permuted.A.row(i) = qp.A.row(199 - i);
    permuted.b(i) = qp.b(199 - i);
    const double s = std::pow(10.0, random.uniform(-3.0, 3.0));
    scaled.A.row(i) *= s;
    scaled.b(i) *= s;
  }
  DenseQp other(35, 200);
  ASSERT_EQ(solve(other, permuted), QpStatus::solved);
  EXPECT_LE(max_abs_diff(other.solution(), solver.solution()), 1e-10);
  EXPECT_LE(max_abs_diff(other.multipliers().reverse(), solver.multipliers()), 1e-9);

  DenseQp scaled_solver(35, 200);
  ASSERT_EQ(solve(scaled_solver, scaled), QpStatus::solved);
  EXPECT_LE(max_abs_diff(scaled_solver.solution(), solver.solution()), 1e-10);
  EXPECT_LE(kkt_residuals(scaled, scaled_solver.solution(), scaled_solver.multipliers()).max(),
            1e-9);
}

TEST(QpCases, IllConditionedHessian) {
  // H with condition number 10⁸ (eigenvalues 1 … 10⁻⁸ on a random basis).
  Random random(7);
  Qp qp = qp_test::random_feasible_qp(random, 20, 100);
  const Eigen::HouseholderQR<MatrixXd> qr(random.uniform_matrix(20, 20));
  const MatrixXd Q = qr.householderQ();
  VectorXd eigenvalues(20);
  for (int i = 0; i < 20; ++i) eigenvalues(i) = std::pow(10.0, -8.0 * i / 19.0);
  qp.H = Q * eigenvalues.asDiagonal() * Q.transpose();
  qp.H = 0.5 * (qp.H + qp.H.transpose()).eval();
  DenseQp solver(20, 100);
  ASSERT_EQ(solve(solver, qp), QpStatus::solved);
  EXPECT_LE(kkt_residuals(qp, solver.solution(), solver.multipliers()).max(), 1e-9);
}

TEST(QpCases, OnlyTheLowerTriangleOfTheHessianIsRead) {
  // The SPC fills only the lower triangle of H (a rank update); whatever the strictly upper
  // triangle holds must not change the result. A solver reading the upper triangle instead
  // would see a different (here indefinite or badly wrong) Hessian.
  Random random(12);
  const Qp qp = qp_test::random_feasible_qp(random, 35, 420);
  Qp lower = qp;
  lower.H.triangularView<Eigen::StrictlyUpper>().setConstant(-7.0);
  DenseQp full(35, 420), only_lower(35, 420);
  ASSERT_EQ(solve(full, qp), QpStatus::solved);
  ASSERT_EQ(solve(only_lower, lower), QpStatus::solved);
  EXPECT_EQ(full.solution(), only_lower.solution());  // same arithmetic: bit-identical
  EXPECT_EQ(full.multipliers(), only_lower.multipliers());
}

TEST(QpCases, DeterministicResults) {
  Random random(8);
  const Qp qp = qp_test::random_feasible_qp(random, 35, 420);
  DenseQp a(35, 420), b(35, 420);
  ASSERT_EQ(solve(a, qp), QpStatus::solved);
  ASSERT_EQ(solve(b, qp), QpStatus::solved);
  EXPECT_EQ(a.solution(), b.solution());
  EXPECT_EQ(a.multipliers(), b.multipliers());
}

TEST(QpCases, MisuseThrows) {
  EXPECT_THROW(DenseQp(0, 3), std::invalid_argument);
  EXPECT_THROW(DenseQp(2, -1), std::invalid_argument);
  EXPECT_THROW(DenseQp(2, 2, {.max_iterations = -1}), std::invalid_argument);
  EXPECT_THROW(DenseQp(2, 2, {.feasibility_tol = 0.0}), std::invalid_argument);
  const Qp qp = two_dimensional_example();
  DenseQp solver(2, 2);
  EXPECT_THROW(solver.solve(qp.H, qp.g, qp.A.topRows(1), qp.b.head(1)), std::invalid_argument);
  EXPECT_THROW(solver.solve(MatrixXd::Identity(3, 3), VectorXd::Zero(3), MatrixXd::Zero(2, 3), qp.b),
               std::invalid_argument);
  EXPECT_THROW(solver.solve(qp.H, qp.g, qp.A, VectorXd::Zero(3)), std::invalid_argument);
}

TEST(QpCases, StatusNames) {
  EXPECT_EQ(std::string(to_string(QpStatus::solved)), "solved");
  EXPECT_EQ(std::string(to_string(QpStatus::max_iterations)), "max_iterations");
  EXPECT_EQ(std::string(to_string(QpStatus::infeasible)), "infeasible");
  EXPECT_EQ(std::string(to_string(QpStatus::numerical_failure)), "numerical_failure");
}

}  // namespace
}  // namespace b747::control
