// DenseQp::solve() must not touch the heap; the count is taken by tests/common/alloc_counter.h
// (its self-check is alloc_counter_test.cpp).
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "alloc_counter.h"
#include "control/qp.h"
#include "qp_test_problems.h"

namespace b747::control {
namespace {

using test_alloc::AllocationCounter;

TEST(QpAlloc, SolveDoesNotAllocate) {
  using qp_test::Qp;
  for (const int inputs : {4, 7}) {
    qp_test::MpcSequence mpc(inputs, 900u + static_cast<unsigned>(inputs));
    const int n = mpc.num_variables(), m = mpc.num_constraints();
    DenseQp warm(n, m);
    DenseQp cold(n, m, {.warm_start = false});
    DenseQp capped(n, m, {.max_iterations = 1, .warm_start = false});
    qp_test::MpcSequence mirrored_mpc(inputs, 900u + static_cast<unsigned>(inputs),
                                      qp_test::MpcSequence::Rows::mirrored_last);
    DenseQp mirrored(n, m, {}, mirrored_mpc.mirror());
    // Inputs that end in every status, built before counting.
    qp_test::Random random(31);
    const Qp random_qp = qp_test::random_feasible_qp(random, n, m);
    Qp infeasible = random_qp;
    infeasible.A.row(1) = -infeasible.A.row(0);
    infeasible.b(1) = -infeasible.b(0) - 1.0;
    Qp indefinite = random_qp;
    indefinite.H(0, 0) = -1.0;

    int statuses_seen[4] = {0, 0, 0, 0};
    AllocationCounter counter;
    for (int step = 1; step <= 60; ++step) {
      const Qp& qp = mpc.qp();
      ++statuses_seen[static_cast<int>(warm.solve(qp.H, qp.g, qp.A, qp.b))];
      ++statuses_seen[static_cast<int>(cold.solve(qp.H, qp.g, qp.A, qp.b))];
      ++statuses_seen[static_cast<int>(capped.solve(qp.H, qp.g, qp.A, qp.b))];
      const Qp& mirrored_qp = mirrored_mpc.qp();
      ++statuses_seen[static_cast<int>(
          mirrored.solve(mirrored_qp.H, mirrored_qp.g, mirrored_mpc.matrix_without_mirrors(), mirrored_qp.b))];
      counter.pause();  // the test harness's own plant step may allocate
      mpc.advance(warm.solution(), step);
      mirrored_mpc.advance(mirrored.solution(), step);
      counter.resume();
    }
    for (const Qp* qp : std::array<const Qp*, 3>{&random_qp, &infeasible, &indefinite}) {
      ++statuses_seen[static_cast<int>(warm.solve(qp->H, qp->g, qp->A, qp->b))];
      ++statuses_seen[static_cast<int>(cold.solve(qp->H, qp->g, qp->A, qp->b))];
    }
    EXPECT_EQ(counter.count(), 0) << "inputs " << inputs;
    for (int status = 0; status < 4; ++status) {
      EXPECT_GT(statuses_seen[status], 0) << to_string(static_cast<QpStatus>(status));
    }
  }
}

}  // namespace
}  // namespace b747::control
