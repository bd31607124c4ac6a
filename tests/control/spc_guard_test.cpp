// Each guard switched on and off: the predictor-growth gate, the prior floor against closed-loop
// windup, the ridge safety net, the QP-failure fallback; and the health signals they feed.
#include <gtest/gtest.h>

#include <cmath>

#include "control/spc.h"
#include "control/spc_predictor.h"
#include "spc_test_plants.h"

namespace b747::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using test::Normal;

SpcParams guard_params(int p, double lambda) {
  SpcParams params;
  params.past_horizon = p;
  params.prediction_horizon = 20;
  params.control_horizon = 2;
  params.forgetting = lambda;
  params.growth_guard = false;
  return params;
}

// Ξ₀ with Θʸ_1 = a·I and Θᵘ_1 = I (others zero): h_d = a^{d−1}·I.
MatrixXd first_order_xi(int m, int l, int p, double a) {
  const int q = m + l;
  MatrixXd xi = MatrixXd::Zero(l, p * q);
  xi.block(0, (p - 1) * q, l, m) = MatrixXd::Identity(l, m);
  xi.block(0, (p - 1) * q + m, l, l) = a * MatrixXd::Identity(l, l);
  return xi;
}

// Absorbs `count` columns with i.i.d. regressors w and y = Ξ w + noise (the predictor does not
// need the columns to be a time series).
void absorb_model(SpcPredictor& predictor, const MatrixXd& xi, int count, Normal& normal,
                  const VectorXd& regressor_scale) {
  for (int k = 0; k < count; ++k) {
    const VectorXd w = regressor_scale.cwiseProduct(normal.vector(xi.cols()));
    const VectorXd y = xi * w + 0.01 * normal.vector(xi.rows());
    predictor.update(w, y);
  }
}

TEST(SpcGuards, GrowthGuardKeepsTheLastAcceptedPredictor) {
  const int m = 2, l = 2, p = 3;
  for (bool guard : {true, false}) {
    Normal normal(8);
    SpcParams params = guard_params(p, 0.9);
    params.growth_guard = guard;
    params.growth_ratio_max = 10.0;
    SpcPredictor predictor(m, l, params);
    const VectorXd ones = VectorXd::Ones(p * (m + l));
    // Start stable (h_d = 0.5^{d−1}), then feed data of an explosive VARX (h_d = 1.3^{d−1}:
    // growth ratio 1.3^10 ≈ 14 over N_p = 20).
    MatrixXd init_u = normal.matrix(m, 400), init_y(l, 400);
    init_y.setZero();
    for (int k = 1; k < 400; ++k) init_y.col(k) = 0.5 * init_y.col(k - 1) + init_u.col(k - 1) + 0.01 * normal.vector(l);
    predictor.initialise(init_u, init_y);
    ASSERT_LT(predictor.growth_ratio(), 1e-2);
    absorb_model(predictor, first_order_xi(m, l, p, 1.3), 300, normal, ones);
    if (guard) {
      EXPECT_GT(predictor.rejected_count(), 0);
      EXPECT_GT(predictor.growth_ratio(), 10.0);  // the latest candidate explodes …
      // … but the accepted Markov parameters do not
      double early = 0.0, late = 0.0;
      for (int d = 1; d <= 20; ++d) {
        const double norm = predictor.markov().middleRows((d - 1) * l, l).norm();
        (d <= 10 ? early : late) = std::max(d <= 10 ? early : late, norm);
      }
      EXPECT_LE(late / early, 10.0 + 1e-12);
    } else {
      EXPECT_EQ(predictor.rejected_count(), 0);
      EXPECT_NEAR(predictor.markov().bottomRows(l).norm(), std::sqrt(2.0) * std::pow(1.3, 19), 0.05 * std::pow(1.3, 19));
    }
  }
}

// Closed-loop windup: after an informative start, data excite only some regressor directions.
// Without a floor the other directions are forgotten (R11 diagonal ~ λ^{k/2}); the prior floor
// keeps about δ_p of the initial information and with it the initial Ξ₀ in those directions.
TEST(SpcGuards, PriorFloorPreventsWindupTowardTheInitialModel) {
  const int m = 2, l = 2, p = 3, nw = p * (m + l);
  const MatrixXd xi_true = first_order_xi(m, l, p, 0.5);
  // An informative start: i.i.d. regressors, no floor.
  Normal normal(4);
  SpcPredictor informative(m, l, guard_params(p, 0.99));
  informative.initialise_from_factor(MatrixXd::Identity(nw + l, nw + l), 1.0);
  absorb_model(informative, xi_true, 2000, normal, VectorXd::Ones(nw));
  double min_diag[2], xi_error[2];
  for (int floor_on = 0; floor_on < 2; ++floor_on) {
    SpcParams params = guard_params(p, 0.99);
    params.prior_floor = floor_on ? 0.1 : 0.0;
    SpcPredictor predictor(m, l, params);
    predictor.initialise_from_factor(informative.factor(), informative.effective_samples());
    VectorXd poor = VectorXd::Constant(nw, 1e-6);
    poor.head(2).setOnes();  // only two regressor directions stay excited
    Normal data(5);
    absorb_model(predictor, xi_true, 3000, data, poor);
    min_diag[floor_on] = predictor.min_diag_r11();
    xi_error[floor_on] = (predictor.xi() - xi_true).norm() / xi_true.norm();
    if (floor_on) {
      EXPECT_EQ(predictor.floor_folds(), 3000);
    }
  }
  // Information in a direction decays like λ^k without the floor; it stays ≳ δ_p of the prior.
  EXPECT_LT(min_diag[0], 1e-4);
  EXPECT_GT(min_diag[1], 0.1);
  EXPECT_LT(xi_error[1], 0.05);
  EXPECT_LT(xi_error[1], xi_error[0]);
}

TEST(SpcGuards, RidgeKeepsR11RegularWhenDirectionsAreNeverExcited) {
  const int m = 1, l = 1, p = 2, nw = p * (m + l);
  for (bool ridge_on : {false, true}) {
    Normal normal(2);
    SpcParams params = guard_params(p, 0.9);
    params.ridge = ridge_on ? 1e-4 : 0.0;
    SpcPredictor predictor(m, l, params);
    predictor.initialise_from_factor(MatrixXd::Identity(nw + l, nw + l), 1.0);
    VectorXd scale = VectorXd::Zero(nw);
    scale(0) = 1.0;  // only one regressor direction ever excited
    absorb_model(predictor, first_order_xi(m, l, p, 0.5), 8000, normal, scale);
    if (ridge_on) {
      // steady state of the cyclic fold: ≈ δ_r on each regressor direction of R11R11ᵀ
      EXPECT_GT(predictor.min_diag_r11(), 0.5 * std::sqrt(1e-4));
      EXPECT_TRUE(predictor.xi().allFinite());
      EXPECT_LT(predictor.cond_estimate_r11(), 1e4);
    } else {
      // unexcited directions fade like 0.9^{k/2}: after 8000 samples R11 has lost them
      EXPECT_LT(predictor.min_diag_r11(), 1e-100);
      EXPECT_GT(predictor.cond_estimate_r11(), 1e100);
    }
  }
}

SpcOperatingPoint unit_operating_point(int m, int l) {
  return {std::vector<double>(m, 0.0), std::vector<double>(m, 1.0), std::vector<double>(l, 0.0),
          std::vector<double>(l, 1.0)};
}

TEST(SpcGuards, HoldsTheLastInputWhenTheQpDoesNotSolve) {
  Normal normal(6);
  test::InnovationPlant plant = test::stable_plant(3, 1, 1, 0.8, 0.8, normal);
  plant.noise_std = 0.01;
  SpcParams params = guard_params(4, 0.99);
  params.output_weight = {1.0};
  params.input_weight = {0.0};
  params.input_rate_weight = {0.01};
  // One active-set change allowed (the slack bound ε ≥ 0 always binds): any further binding
  // constraint makes the QP stop at max_iterations.
  Spc spc(1, 1, params, unit_operating_point(1, 1), QpSettings{.max_iterations = 1, .warm_start = false});
  MatrixXd U = normal.matrix(1, 300), Y(1, 300);
  for (int k = 0; k < 300; ++k) {
    const VectorXd e = plant.noise_std * normal.vector(1);
    Y.col(k) = plant.output(e);
    plant.advance(U.col(k), e);
  }
  spc.initialise(U, Y);
  VectorXd r(1);
  r << 0.2;
  VectorXd y = plant.output(VectorXd::Zero(1));
  const VectorXd u_free = spc.step(y, r);  // nothing binds: solved
  ASSERT_EQ(spc.report().status, SpcStatus::solved);
  spc.set_input_limits(VectorXd::Constant(1, -1.0), VectorXd::Constant(1, 1.0), VectorXd::Constant(1, -1e-4),
                       VectorXd::Constant(1, 1e-4));
  r << 50.0;  // far away: the rate bound binds
  const VectorXd u_next = spc.step(y, r);
  EXPECT_EQ(spc.report().status, SpcStatus::held_last_input);
  EXPECT_EQ(spc.report().qp_status, QpStatus::max_iterations);
  EXPECT_EQ(u_next(0), u_free(0));
  EXPECT_EQ(spc.health().qp_failures, 1);
  EXPECT_STREQ(to_string(spc.report().status), "held_last_input");
}

TEST(SpcGuards, HealthSignals) {
  Normal normal(12);
  const int m = 2, l = 2;
  test::InnovationPlant plant = test::stable_plant(4, m, l, 0.8, 0.7, normal);
  plant.noise_std = 0.1;
  SpcParams params = guard_params(10, 0.999);
  params.output_weight = {1.0, 1.0};
  params.input_weight = {0.0, 0.0};
  params.input_rate_weight = {0.1, 0.1};
  params.limit_usage_memory = 50;
  Spc spc(m, l, params, unit_operating_point(m, l));
  MatrixXd U = normal.matrix(m, 3000), Y(l, 3000);
  for (int k = 0; k < 3000; ++k) {
    const VectorXd e = plant.noise_std * normal.vector(l);
    Y.col(k) = plant.output(e);
    plant.advance(U.col(k), e);
  }
  spc.initialise(U, Y);
  // Open loop on the same plant: the a-priori innovation is consistent with Σ̂ = R22R22ᵀ/N_eff.
  double normalised = 0.0;
  for (int k = 0; k < 500; ++k) {
    const VectorXd e = plant.noise_std * normal.vector(l);
    const VectorXd u = normal.vector(m);
    spc.observe(plant.output(e), u);
    plant.advance(u, e);
    if (k >= 10) normalised += spc.health().innovation_normalised;
  }
  EXPECT_NEAR(normalised / 490.0, 1.0, 0.15);
  EXPECT_GT(spc.health().min_diag_r11, 0.0);
  EXPECT_GE(spc.health().cond_estimate_r11, 1.0);
  EXPECT_GT(spc.health().input_effect.minCoeff(), 0.1);
  const MatrixXd h_true = plant.markov(20);
  EXPECT_NEAR(spc.health().input_effect(0), h_true.col(0).norm(), 0.1 * h_true.col(0).norm());
  // Input 0 stuck (u_min = u_max): its limit fraction goes to 1; the free input 1 stays off its
  // wide bounds.
  VectorXd u_min(m), u_max(m);
  u_min << 0.0, -10.0;
  u_max << 0.0, 10.0;
  spc.set_input_limits(u_min, u_max, VectorXd::Constant(m, -10.0), VectorXd::Constant(m, 10.0));
  VectorXd r = VectorXd::Zero(l);
  for (int k = 0; k < 300; ++k) {
    const VectorXd e = plant.noise_std * normal.vector(l);
    r << 0.5 * ((k / 50) % 2), 0.0;
    const VectorXd y = plant.output(e);
    plant.advance(spc.step(y, r), e);
    ASSERT_EQ(spc.report().status, SpcStatus::solved);
  }
  EXPECT_GT(spc.health().limit_fraction(0), 0.99);
  EXPECT_LT(spc.health().limit_fraction(1), 0.01);
  EXPECT_GT(spc.health().steps, 299);
}

}  // namespace
}  // namespace b747::control
