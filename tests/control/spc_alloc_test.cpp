// Spc::step() and Spc::observe() must not touch the heap; the count is taken by
// tests/common/alloc_counter.h (its self-check is alloc_counter_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "alloc_counter.h"
#include "control/spc.h"
#include "spc_test_plants.h"

namespace b747::control {
namespace {

using test_alloc::AllocationCounter;

// The production sizes (m = 4 and 7, l = 7, p = 20, N_c = 5, N_p = 50) with every guard on,
// soft output bounds, held and previewed references, a limit change (relaxation), observe(),
// the learning gate, and the dead-input test armed by a reset from flown data with thresholds
// low enough that it declares two stuck inputs (and re-places them) while the count runs: two
// switches of the QP to fewer live inputs.
TEST(SpcAlloc, StepDoesNotAllocate) {
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  for (const int m : {4, 7}) {
    const int l = 7;
    test::Normal normal(40u + static_cast<unsigned>(m));
    test::InnovationPlant plant = test::stable_plant(10, m, l, 0.9, 0.99, normal);
    plant.noise_std = 0.05;
    SpcParams params;
    params.past_horizon = 20;
    params.prediction_horizon = 50;
    params.control_horizon = 5;
    params.forgetting = 0.999;
    params.prior_floor = 0.1;
    params.ridge = 1e-6;
    params.output_weight = {1, 10, 0, 0.5, 0, 4, 0};
    params.input_weight.assign(m, 1e-3);
    params.input_rate_weight.assign(m, 1.0);
    params.learning_gate_innovation = 20.0;
    params.learning_gate_hold = 5;
    params.learning_delay = 5;
    params.dead_input_window = 10;
    params.dead_input_evidence = 1.0;
    params.dead_input_share = 0.0;
    params.dead_input_max = 2;
    SpcOperatingPoint op{std::vector<double>(m, 0.0), std::vector<double>(m, 1.0), std::vector<double>(l, 0.0),
                         std::vector<double>(l, 1.0)};
    Spc spc(m, l, params, op);
    const int samples = 1100;
    MatrixXd U = normal.matrix(m, samples), Y(l, samples);
    for (int k = 0; k < samples; ++k) {
      const VectorXd e = plant.noise_std * normal.vector(l);
      Y.col(k) = plant.output(e);
      plant.advance(U.col(k), e);
    }
    spc.initialise(U, Y);
    spc.reset(U.rightCols(params.past_horizon), Y.rightCols(params.past_horizon));  // arms the test
    const VectorXd wide = VectorXd::Constant(m, 2.0), narrow = VectorXd::Constant(m, 0.1);
    const VectorXd rate = VectorXd::Constant(m, 0.2);
    const VectorXd minus_narrow = -narrow, minus_rate = -rate;  // no temporaries while counting
    VectorXd y_max = VectorXd::Constant(l, INFINITY);
    y_max(1) = 0.5;
    spc.set_output_limits(-y_max, y_max);
    spc.set_input_limits(-wide, wide, -rate, rate);
    VectorXd r = VectorXd::Zero(l), e(l), y(l);
    MatrixXd r_future = MatrixXd::Zero(l, 50);
    const VectorXd u_observed = VectorXd::Zero(m);
    VectorXd u_plant(m);

    AllocationCounter counter;
    for (int k = 0; k < 120; ++k) {
      counter.pause();  // the plant simulation below is test harness
      e = plant.noise_std * normal.vector(l);
      y = plant.output(e);
      r(0) = (k / 30) % 2 ? 1.0 : -1.0;
      r_future.row(1).setConstant(0.3 * r(0));
      counter.resume();
      if (k == 60) spc.set_input_limits(minus_narrow, narrow, minus_rate, rate);  // a fault shrinks the box
      const VectorXd& u = k % 3 == 0 ? spc.step_preview(y, r_future) : spc.step(y, r);
      counter.pause();
      u_plant = u;
      if (k >= 20) u_plant(0) = 1.5;  // inputs 0 and 1 stick: the test declares them dead
      if (k >= 20) u_plant(1) = -1.5;
      plant.advance(u_plant, e);
      counter.resume();
    }
    spc.observe(y, u_observed);
    EXPECT_EQ(counter.count(), 0) << "m = " << m;
    EXPECT_GT(spc.health().relaxed_limits, 0);
    EXPECT_GT(spc.health().updates, 0);
    EXPECT_LT(spc.health().updates, spc.health().steps);  // the gate shut at times
    EXPECT_EQ(spc.health().dead.sum(), 2);  // two declarations, two QP switches, under the count
  }
}

}  // namespace
}  // namespace b747::control
