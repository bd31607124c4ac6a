// DenseQp with mirrored rows (QpMirror) against the same problem with every row written out:
// the same minimiser, multipliers and active set, and the KKT conditions of the written-out
// problem, on random problems and on the SPC-shaped sequence whose lower output bounds are
// the mirrors of the upper ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "control/qp.h"
#include "qp_test_problems.h"

namespace b747::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using qp_test::kkt_residuals;
using qp_test::Qp;
using qp_test::Random;

double max_abs_diff(const VectorXd& a, const VectorXd& b) { return (a - b).lpNorm<Eigen::Infinity>(); }

std::vector<int> active_rows(const DenseQp& solver) {  // as a set: the order of adds may differ
  std::vector<int> rows(solver.active_set().begin(), solver.active_set().end());
  std::sort(rows.begin(), rows.end());
  return rows;
}

TEST(QpMirror, MirroredRowsSolveTheProblemWrittenOut) {
  struct Case {
    int n, m;
    QpMirror mirror;
  };
  // The SPC's own shape (the slack column unflipped), rows whose mirror is their negative
  // (a band l ≤ aᵀx ≤ h), rows whose mirror is a copy (columns = 0: parallel rows), a split in
  // the middle, and every row of A mirrored (2·rows = m).
  const Case cases[] = {{36, 480, {200, 35}}, {31, 421, {200, 30}}, {20, 150, {60, 20}},
                        {20, 150, {60, 0}},   {25, 200, {90, 11}},  {20, 160, {80, 19}}};
  Random random(41);
  int active_total = 0, mirrors_active = 0, problems = 0;
  for (const Case& c : cases)
    for (int k = 0; k < 40; ++k, ++problems) {
      const auto vertex = k % 2 == 0 ? qp_test::Vertex::generic : qp_test::Vertex::degenerate;
      Qp qp = qp_test::random_feasible_qp(random, c.n, c.m, k % 3 == 0 ? 1e-4 : 1e-2, vertex, c.mirror);
      // one-sided pairs: a row or its mirror switched off (b = +∞), about one in five of each
      for (int i = c.m - 2 * c.mirror.rows; i < c.m; ++i)
        if (random.uniform() < 0.2) qp.b(i) = qp_test::kInf;
      DenseQp written_out(c.n, c.m), mirrored(c.n, c.m, {}, c.mirror);
      ASSERT_EQ(mirrored.num_matrix_rows(), c.m - c.mirror.rows);
      ASSERT_EQ(written_out.solve(qp.H, qp.g, qp.A, qp.b), QpStatus::solved);
      ASSERT_EQ(mirrored.solve(qp.H, qp.g, qp.A.topRows(c.m - c.mirror.rows), qp.b), QpStatus::solved)
          << "n " << c.n << " problem " << k;
      ASSERT_LE(kkt_residuals(qp, mirrored.solution(), mirrored.multipliers()).max(), 1e-9);
      EXPECT_LE(max_abs_diff(mirrored.solution(), written_out.solution()), 1e-10);
      if (vertex == qp_test::Vertex::generic) {  // a degenerate vertex has no unique multipliers
        EXPECT_LE(max_abs_diff(mirrored.multipliers(), written_out.multipliers()), 1e-9);
        EXPECT_EQ(active_rows(mirrored), active_rows(written_out));
      }
      active_total += mirrored.active_set_size();
      for (int row : mirrored.active_set()) mirrors_active += row >= c.m - c.mirror.rows;
    }
  EXPECT_GT(active_total, 5 * problems);
  EXPECT_GT(mirrors_active, problems);  // the mirrors bind too
}

// The closed loop of MpcSequence, warm-started, with the lower output bounds passed as mirrors.
TEST(QpMirror, SpcShapedSequenceAgreesWithTheWrittenOutRows) {
  int lower_bounds_active = 0;
  for (const int inputs : {4, 7}) {
    qp_test::MpcSequence mpc(inputs, 300u + static_cast<unsigned>(inputs), qp_test::MpcSequence::Rows::mirrored_last);
    const int n = mpc.num_variables(), m = mpc.num_constraints();
    DenseQp written_out(n, m), mirrored(n, m, {}, mpc.mirror());
    for (int step = 1; step <= 300; ++step) {
      const Qp& qp = mpc.qp();
      ASSERT_EQ(written_out.solve(qp.H, qp.g, qp.A, qp.b), QpStatus::solved) << "step " << step;
      ASSERT_EQ(mirrored.solve(qp.H, qp.g, mpc.matrix_without_mirrors(), qp.b), QpStatus::solved)
          << "step " << step;
      ASSERT_LE(kkt_residuals(qp, mirrored.solution(), mirrored.multipliers()).max(), 1e-9) << "step " << step;
      const double scale = 1.0 + written_out.solution().lpNorm<Eigen::Infinity>();
      ASSERT_LE(max_abs_diff(mirrored.solution(), written_out.solution()), 1e-9 * scale) << "step " << step;
      for (int row : mirrored.active_set()) lower_bounds_active += row >= m - mpc.mirror().rows;
      mpc.advance(mirrored.solution(), step);
    }
  }
  EXPECT_GT(lower_bounds_active, 20);  // the mirrors really bind
}

TEST(QpMirror, MisuseThrows) {
  EXPECT_THROW(DenseQp(2, 3, {}, {.rows = 2}), std::invalid_argument);  // more mirrors than rows
  EXPECT_THROW(DenseQp(2, 4, {}, {.rows = -1}), std::invalid_argument);
  EXPECT_THROW(DenseQp(2, 4, {}, {.rows = 1, .columns = 3}), std::invalid_argument);
  EXPECT_THROW(DenseQp(2, 4, {}, {.rows = 1, .columns = -1}), std::invalid_argument);
  DenseQp solver(2, 4, {}, {.rows = 1, .columns = 1});
  EXPECT_EQ(solver.num_constraints(), 4);
  EXPECT_EQ(solver.num_matrix_rows(), 3);
  const MatrixXd H = MatrixXd::Identity(2, 2);
  const VectorXd g = VectorXd::Ones(2), b = VectorXd::Ones(4);
  EXPECT_THROW(solver.solve(H, g, MatrixXd::Ones(4, 2), b), std::invalid_argument);  // the mirror written out
  EXPECT_THROW(solver.solve(H, g, MatrixXd::Ones(3, 2), b.head(3)), std::invalid_argument);
  EXPECT_EQ(solver.solve(H, g, MatrixXd::Ones(3, 2), b), QpStatus::solved);
}

}  // namespace
}  // namespace b747::control
