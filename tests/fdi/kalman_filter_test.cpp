// A Kalman filter matched to the plant produces white innovations with covariance S; one with a
// wrong model does not. Checked by chi-square statistics of the whitened innovations.
#include "fdi/kalman_filter.h"

#include <gtest/gtest.h>

#include <vector>

#include "fdi/chi_square.h"
#include "linear_test_systems.h"

namespace b747::fdi {
namespace {

using testing::Normal;
using testing::PlantSimulator;
using testing::StepExcitation;

struct WhitenessStatistics {
  double nis_sum = 0;         // Σ ||e_k||², χ²(N p) under the hypothesis
  double lag_statistic = 0;   // N Σ_lags Σ_entries Ĉ_ℓ², ≈ χ²(L p²) under the hypothesis
  double max_covariance_z = 0;  // largest |z-score| of (1/N) Σ e e' − I
  int samples = 0;
};

constexpr int kLags = 5;

// Runs the filter on data from `truth` and whitens each innovation by its own S.
WhitenessStatistics whiteness(const NominalModel& truth, const NominalModel& filter_model,
                              std::uint64_t seed, int samples) {
  PlantSimulator plant(truth, seed);
  StepExcitation excitation(truth.B.cols(), seed + 1);
  LinearModel model{"filter", filter_model.A, filter_model.B, filter_model.C, filter_model.Q, {}};
  KalmanFilter filter(truth.A.rows(), truth.C.rows());
  filter.set(Eigen::VectorXd::Zero(truth.A.rows()), filter_model.P0);
  const Eigen::Index p = truth.C.rows();
  const int burn_in = 200;
  std::vector<Eigen::VectorXd> e;
  for (int k = 0; k < burn_in + samples; ++k) {
    const Eigen::VectorXd u = excitation.next();
    const Eigen::VectorXd y = plant.step(u);
    filter.predict(model, u);
    filter.update(model.C, truth.R, y);
    if (k >= burn_in) {
      e.push_back(filter.innovation_covariance().llt().matrixL().solve(filter.innovation()));
    }
  }
  WhitenessStatistics s;
  s.samples = samples;
  const double N = samples;
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(p, p);
  for (const auto& v : e) {
    s.nis_sum += v.squaredNorm();
    covariance += v * v.transpose() / N;
  }
  for (Eigen::Index i = 0; i < p; ++i) {
    for (Eigen::Index j = 0; j < p; ++j) {
      const double sd = (i == j ? std::sqrt(2.0) : 1.0) / std::sqrt(N);
      s.max_covariance_z = std::max(s.max_covariance_z, std::abs(covariance(i, j) - (i == j)) / sd);
    }
  }
  for (int lag = 1; lag <= kLags; ++lag) {
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(p, p);
    for (std::size_t k = static_cast<std::size_t>(lag); k < e.size(); ++k) {
      c += e[k] * e[k - static_cast<std::size_t>(lag)].transpose() / N;
    }
    s.lag_statistic += N * c.squaredNorm();
  }
  return s;
}

TEST(KalmanFilter, InnovationsAreWhiteWithPredictedCovariance) {
  const NominalModel plant = testing::random_plant(8, 4, 7, 11);
  const WhitenessStatistics s = whiteness(plant, plant, 12, 20000);
  const double dof = s.samples * 7.0;
  // Two-sided 0.1 % bounds on the total NIS; 0.1 % upper bound on the lag correlations.
  EXPECT_GT(s.nis_sum, chi_square_quantile(0.0005, dof));
  EXPECT_LT(s.nis_sum, chi_square_quantile(0.9995, dof));
  EXPECT_LT(s.lag_statistic, chi_square_quantile(0.999, kLags * 49.0));
  EXPECT_LT(s.max_covariance_z, 4.5);  // 49 entries: P(max |z| > 4.5) < 4e-4
}

TEST(KalmanFilter, WrongModelFailsTheSameTests) {
  const NominalModel plant = testing::random_plant(8, 4, 7, 11);
  NominalModel wrong = plant;
  wrong.A *= 0.98;
  const WhitenessStatistics s = whiteness(plant, wrong, 12, 20000);
  EXPECT_GT(s.lag_statistic, chi_square_quantile(0.999, kLags * 49.0));
  EXPECT_GT(s.nis_sum, chi_square_quantile(0.9995, s.samples * 7.0));
}

}  // namespace
}  // namespace b747::fdi
