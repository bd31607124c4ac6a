// DeadInputTest against brute force: J_i(c) recomputed by re-predicting with input i's past
// values replaced by c (SpcPredictor::predict_one), whitened by R22, and minimised exactly
// (J_i is a parabola in c: three evaluations fix it).
#include "control/dead_input_test.h"

#include <gtest/gtest.h>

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
  std::vector<VectorXd> windows, outputs;
  for (int t = 0; t < samples; ++t) {
    VectorXd w = normal.vector(p * q), y = normal.vector(l), y_hat(l);
    predictor.predict_one(w, y_hat);
    test.add(predictor, w, y - y_hat);
    windows.push_back(w);
    outputs.push_back(y);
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
  for (int i = 0; i < m; ++i) {
    const double f0 = whitened_energy(i, 0.0), f1 = whitened_energy(i, 1.0), f2 = whitened_energy(i, 2.0);
    const double a = 0.5 * (f2 - 2.0 * f1 + f0), b = f1 - f0 - a;  // f(c) = a c² + b c + f0
    const double c_star = -b / (2.0 * a);
    const double J_i = f0 + b * c_star + a * c_star * c_star;
    EXPECT_NEAR(test.estimate()(i), c_star, 1e-9 * (1.0 + std::abs(c_star))) << i;
    EXPECT_NEAR(test.evidence()(i), J0 - J_i, 1e-9 * J0) << i;
  }

  test.clear();
  EXPECT_FALSE(test.full());
  EXPECT_EQ(test.evidence().cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace b747::control
