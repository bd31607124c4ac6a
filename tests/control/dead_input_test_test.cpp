// DeadInputTest against brute force: J_i(c) recomputed by re-predicting with input i's past
// values replaced by c (SpcPredictor::predict_one), whitened by R22, and minimised exactly
// (J_i is a parabola in c: three evaluations fix it), freely and within a travel.
#include "control/dead_input_test.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "spc_test_plants.h"

namespace b747::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

TEST(DeadInputTest, EvidenceAndEstimateEqualBruteForce) {
  constexpr int m = 3, l = 2, p = 4, window = 12, samples = 30;
  test::Normal normal(77);
  SpcParams params;
  params.past_horizon = p;
  params.prediction_horizon = 6;
  params.control_horizon = 2;
  params.forgetting = 1.0;
  SpcPredictor predictor(m, l, params);
  predictor.initialise(normal.matrix(m, 200), normal.matrix(l, 200));

  DeadInputTest test(m, l, p, window);
  const int q = m + l;
  std::vector<VectorXd> windows, outputs, innovations;
  for (int t = 0; t < samples; ++t) {
    VectorXd w = normal.vector(p * q), y = normal.vector(l), y_hat(l);
    predictor.predict_one(w, y_hat);
    test.add(predictor, w, y - y_hat);
    windows.push_back(w);
    outputs.push_back(y);
    innovations.push_back(y - y_hat);
  }
  ASSERT_TRUE(test.full());

  auto whitened_energy = [&](int input, double c) {  // Σ over the window of ‖ẽ_t(H_i, c)‖²
    double sum = 0.0;
    for (int t = samples - window; t < samples; ++t) {
      VectorXd w = windows[static_cast<size_t>(t)], y_hat(l);
      if (input >= 0)
        for (int s = 0; s < p; ++s) w(s * q + input) = c;
      predictor.predict_one(w, y_hat);
      VectorXd e = outputs[static_cast<size_t>(t)] - y_hat;
      predictor.whiten(e);
      sum += e.squaredNorm();
    }
    return sum;
  };
  const double J0 = whitened_energy(-1, 0.0);
  EXPECT_NEAR(test.innovation_energy(), J0, 1e-9 * J0);
  VectorXd a(m), b(m), f0(m), c_star(m);  // J_i(c) = a c² + b c + f0
  for (int i = 0; i < m; ++i) {
    f0(i) = whitened_energy(i, 0.0);
    const double f1 = whitened_energy(i, 1.0), f2 = whitened_energy(i, 2.0);
    a(i) = 0.5 * (f2 - 2.0 * f1 + f0(i));
    b(i) = f1 - f0(i) - a(i);
    c_star(i) = -b(i) / (2.0 * a(i));
    const double J_i = f0(i) + b(i) * c_star(i) + a(i) * c_star(i) * c_star(i);
    EXPECT_NEAR(test.estimate()(i), c_star(i), 1e-9 * (1.0 + std::abs(c_star(i)))) << i;
    EXPECT_NEAR(test.evidence()(i), J0 - J_i, 1e-9 * J0) << i;
  }

  // Within a travel that excludes c* from above (input 0), from below (input 1) or not at all
  // (input 2): c is the nearest end, and the evidence is J_0 − J_i there (less than before).
  DeadInputTest bounded(m, l, p, window);
  VectorXd lo(m), hi(m);
  lo << c_star(0) - 3.0, c_star(1) + 0.5, c_star(2) - 1.0;
  hi << c_star(0) - 0.5, c_star(1) + 3.0, c_star(2) + 1.0;
  bounded.set_travel(lo, hi);
  for (int t = 0; t < samples; ++t)
    bounded.add(predictor, windows[static_cast<size_t>(t)], innovations[static_cast<size_t>(t)]);
  for (int i = 0; i < m; ++i) {
    const double c = std::clamp(c_star(i), lo(i), hi(i));
    EXPECT_NEAR(bounded.estimate()(i), c, 1e-9 * (1.0 + std::abs(c))) << i;
    EXPECT_NEAR(bounded.evidence()(i), J0 - (f0(i) + b(i) * c + a(i) * c * c), 1e-9 * J0) << i;
  }
  EXPECT_LT(bounded.evidence()(0), test.evidence()(0));
  EXPECT_LT(bounded.evidence()(1), test.evidence()(1));
  EXPECT_EQ(bounded.evidence()(2), test.evidence()(2));
  EXPECT_THROW(bounded.set_travel(hi, lo), std::invalid_argument);
  EXPECT_THROW(bounded.set_travel(lo.head(2), hi.head(2)), std::invalid_argument);

  test.clear();
  EXPECT_FALSE(test.full());
  EXPECT_EQ(test.evidence().cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace b747::control
