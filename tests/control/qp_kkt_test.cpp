// DenseQp against independent truth: KKT conditions on many random and MPC-shaped problems of
// production size, and exhaustive active-set enumeration on tiny problems.
#include <gtest/gtest.h>

#include <cstdio>
#include <utility>

#include "control/qp.h"
#include "qp_test_problems.h"

namespace b747::control {
namespace {

using qp_test::kkt_residuals;
using qp_test::KktResiduals;
using qp_test::Random;

constexpr double kKktTol = 1e-9;

void expect_kkt(const qp_test::Qp& qp, const DenseQp& solver, KktResiduals& worst) {
  const KktResiduals k = kkt_residuals(qp, solver.solution(), solver.multipliers());
  worst.stationarity = std::max(worst.stationarity, k.stationarity);
  worst.primal = std::max(worst.primal, k.primal);
  worst.dual = std::max(worst.dual, k.dual);
  worst.complementarity = std::max(worst.complementarity, k.complementarity);
}

void report(const char* what, const KktResiduals& worst) {
  std::printf("%s worst KKT residuals: stationarity %.2e primal %.2e dual %.2e compl %.2e\n",
              what, worst.stationarity, worst.primal, worst.dual, worst.complementarity);
}

// Random feasible problems of the sizes size(k) = (n, rows) gives, H condition up to about 10⁴,
// half of them with a degenerate optimal vertex: every one solved within the KKT tolerance, and
// the set must exercise the active set, not just the unconstrained minimiser.
template <class Size>
void expect_random_problems_satisfy_kkt(unsigned seed, int problems, Size size, const char* what) {
  Random random(seed);
  KktResiduals worst;
  int active_total = 0;
  for (int k = 0; k < problems; ++k) {
    const auto [n, m] = size(k, random);
    const double delta = k % 3 == 0 ? 1e-4 : (k % 3 == 1 ? 1e-2 : 1.0);
    const auto vertex = k % 4 < 2 ? qp_test::Vertex::generic : qp_test::Vertex::degenerate;
    const qp_test::Qp qp = qp_test::random_feasible_qp(random, n, m, delta, vertex);
    DenseQp solver(n, m);
    const QpStatus status = solver.solve(qp.H, qp.g, qp.A, qp.b);
    ASSERT_EQ(status, QpStatus::solved) << "problem " << k << ": " << to_string(status);
    const KktResiduals residuals = kkt_residuals(qp, solver.solution(), solver.multipliers());
    ASSERT_LE(residuals.max(), kKktTol) << "problem " << k << " (n = " << n << ", " << m << " rows)";
    expect_kkt(qp, solver, worst);
    active_total += solver.active_set_size();
  }
  report(what, worst);
  EXPECT_GT(active_total, 5 * problems);
}

// 10⁴ problems, n ∈ {20, 35} and 100–450 rows.
TEST(QpKkt, RandomProductionSizeProblemsSatisfyKkt) {
  expect_random_problems_satisfy_kkt(
      20260412, 10000,
      [](int k, Random& random) { return std::pair{k % 2 == 0 ? 20 : 35, random.integer(100, 450)}; },
      "random n=20/35");
}

// The sizes the app flies at N_p = 50 with soft bounds on all 7 outputs: n = N_c·m + 1 and
// 4·N_c·m + 1 + 2·N_p·7 rows, for m = 4 (n = 21, 781 rows) and m = 7 (n = 36, 841 rows).
TEST(QpKkt, RandomProblemsOfTheFlownSizeSatisfyKkt) {
  constexpr int kControlHorizon = 5, kPredictionHorizon = 50, kOutputs = 7;
  expect_random_problems_satisfy_kkt(
      20261212, 1000,
      [](int k, Random&) {
        const int inputs = k % 2 == 0 ? 4 : 7;
        return std::pair{kControlHorizon * inputs + 1,
                         4 * kControlHorizon * inputs + 1 + 2 * kPredictionHorizon * kOutputs};
      },
      "random n=21/781 rows, n=36/841 rows");
}

// The SPC-shaped sequence (hard u and Δu bounds, soft output bounds with a slack), closed loop:
// KKT on every solve, and the warm-started solver agrees with a cold one at fewer iterations.
TEST(QpKkt, MpcSequenceWarmStartMatchesColdStart) {
  for (const int inputs : {4, 7}) {
    qp_test::MpcSequence mpc(inputs, 77u + static_cast<unsigned>(inputs));
    const int n = mpc.num_variables(), m = mpc.num_constraints();
    DenseQp warm(n, m);
    DenseQp cold(n, m, {.warm_start = false});
    KktResiduals worst;
    long warm_iterations = 0, cold_iterations = 0;
    int active_total = 0;
    constexpr int kSteps = 400;
    for (int step = 1; step <= kSteps; ++step) {
      const qp_test::Qp& qp = mpc.qp();
      ASSERT_EQ(warm.solve(qp.H, qp.g, qp.A, qp.b), QpStatus::solved) << "step " << step;
      ASSERT_EQ(cold.solve(qp.H, qp.g, qp.A, qp.b), QpStatus::solved) << "step " << step;
      ASSERT_LE(kkt_residuals(qp, warm.solution(), warm.multipliers()).max(), kKktTol);
      ASSERT_LE(kkt_residuals(qp, cold.solution(), cold.multipliers()).max(), kKktTol);
      const double scale = 1.0 + cold.solution().lpNorm<Eigen::Infinity>();
      ASSERT_LE((warm.solution() - cold.solution()).lpNorm<Eigen::Infinity>(), 1e-9 * scale)
          << "step " << step;
      expect_kkt(qp, warm, worst);
      warm_iterations += warm.iterations();
      cold_iterations += cold.iterations();
      active_total += cold.active_set_size();
      mpc.advance(warm.solution(), step);
    }
    std::printf("MPC m=%d (n=%d, %d rows): mean active %.1f, iterations warm %.2f cold %.2f\n",
                inputs, n, m, double(active_total) / kSteps, double(warm_iterations) / kSteps,
                double(cold_iterations) / kSteps);
    report("MPC warm", worst);
    EXPECT_GT(active_total, 2 * kSteps);     // constraints really bind
    EXPECT_LT(2 * warm_iterations, cold_iterations);  // warm start at least halves the work
  }
}

// Every subset of at most n rows is checked for KKT: the optimum is unique (H ≻ 0), and no
// qualifying subset proves infeasibility. b is random, so a fair share is infeasible.
TEST(QpKkt, TinyProblemsAgreeWithActiveSetEnumeration) {
  Random random(4242);
  int infeasible = 0, solved = 0;
  for (int k = 0; k < 10000; ++k) {
    const int n = random.integer(1, 3);
    const int m = random.integer(0, 6);
    qp_test::Qp qp;
    const Eigen::MatrixXd M = random.uniform_matrix(n, n);
    qp.H = M.transpose() * M + 0.1 * Eigen::MatrixXd::Identity(n, n);
    qp.g = 2.0 * random.uniform_vector(n);
    qp.A = random.uniform_matrix(m, n);
    qp.b = m > 0 ? Eigen::VectorXd(random.uniform_vector(m).array() - 0.3) : Eigen::VectorXd();
    for (int i = 0; i < m; ++i)
      if (random.uniform() < 0.1) qp.b(i) = qp_test::kInf;
    const std::optional<Eigen::VectorXd> truth = qp_test::brute_force_minimiser(qp);
    DenseQp solver(n, m);
    const QpStatus status = solver.solve(qp.H, qp.g, qp.A, qp.b);
    if (!truth) {
      ASSERT_EQ(status, QpStatus::infeasible) << "problem " << k;
      ++infeasible;
      continue;
    }
    ASSERT_EQ(status, QpStatus::solved) << "problem " << k;
    ASSERT_LE((solver.solution() - *truth).lpNorm<Eigen::Infinity>(),
              1e-9 * (1.0 + truth->lpNorm<Eigen::Infinity>()))
        << "problem " << k;
    ASSERT_LE(kkt_residuals(qp, solver.solution(), solver.multipliers()).max(), kKktTol);
    ++solved;
  }
  std::printf("enumeration: %d solved, %d infeasible\n", solved, infeasible);
  EXPECT_GT(infeasible, 500);
  EXPECT_GT(solved, 5000);
}

}  // namespace
}  // namespace b747::control
