// A Kalman filter matched to the plant produces white innovations with covariance S; one with a
// wrong model does not. Checked by chi-square statistics of the whitened innovations.
#include "fdi/kalman_filter.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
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

// The update multiplies the Joseph form out; on a covariance with a tiny-noise output it must
// still give the Joseph form's P and the textbook gain, also in that output's direction.
// Also with outputs that see only the leading states (the bank's C: its trailing columns zero).
TEST(KalmanFilter, UpdateEqualsTheJosephForm) {
  const NominalModel plant = testing::random_plant(8, 4, 7, 21);
  std::mt19937_64 rng(22);
  std::normal_distribution<double> normal;
  const Eigen::MatrixXd F = Eigen::MatrixXd::NullaryExpr(8, 8, [&] { return normal(rng); });
  const Eigen::MatrixXd P = F * F.transpose() + 1e-3 * Eigen::MatrixXd::Identity(8, 8);
  Eigen::MatrixXd R = plant.R;
  R(0, 0) = 1e-11;  // an attitude sensor of Table 2
  const Eigen::VectorXd x = Eigen::VectorXd::NullaryExpr(8, [&] { return normal(rng); });
  const Eigen::VectorXd y = Eigen::VectorXd::NullaryExpr(7, [&] { return normal(rng); });
  for (const int unseen : {0, 3}) {
    SCOPED_TRACE(unseen);
    Eigen::MatrixXd C = plant.C;
    C.rightCols(unseen).setZero();
    KalmanFilter filter(8, 7);
    filter.set(x, P);
    filter.update(C, R, y);

    const Eigen::MatrixXd S = C * P * C.transpose() + R;
    const Eigen::MatrixXd K = P * C.transpose() * S.inverse();
    const Eigen::MatrixXd I_KC = Eigen::MatrixXd::Identity(8, 8) - K * C;
    const Eigen::MatrixXd joseph = I_KC * P * I_KC.transpose() + K * R * K.transpose();
    EXPECT_LT((filter.P() - joseph).norm(), 1e-10 * joseph.norm());
    EXPECT_LT((filter.innovation_covariance() - S).norm(), 1e-12 * S.norm());
    const double c0Pc0 = (C.row(0) * filter.P() * C.row(0).transpose())(0, 0);
    const double c0Jc0 = (C.row(0) * joseph * C.row(0).transpose())(0, 0);
    // in the tiny-noise sensor's direction the posterior variance is about R(0, 0); the form
    // multiplied out cancels terms of the size of P there, and keeps it to 1e-3 of R (5e-4 here)
    EXPECT_GT(c0Pc0, 0);
    EXPECT_LT(std::abs(c0Pc0 - c0Jc0), 1e-3 * R(0, 0));
    EXPECT_LT((filter.x() - (x + K * (y - C * x))).norm(), 1e-10 * x.norm());
    EXPECT_EQ(filter.P(), filter.P().transpose());
    EXPECT_GT(filter.P().selfadjointView<Eigen::Lower>().eigenvalues().minCoeff(), 0);
  }
}

// predict() treats the trailing rows of A that hold only their diagonal entry as a diagonal;
// the result is the full A P A' + Q, whatever the structure (none, the bank's, a coupled last row).
TEST(KalmanFilter, PredictEqualsTheFullCovarianceProductForAnyRowStructure) {
  constexpr int n = 9;
  std::mt19937_64 rng(31);
  std::normal_distribution<double> normal;
  const Eigen::MatrixXd F = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
  const Eigen::MatrixXd P = F * F.transpose() + 1e-3 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::VectorXd x = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
  LinearModel model;
  model.B = Eigen::MatrixXd::NullaryExpr(n, 2, [&] { return normal(rng); });
  model.C = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd G = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
  model.Q = G * G.transpose();
  const Eigen::VectorXd u = Eigen::VectorXd::NullaryExpr(2, [&] { return normal(rng); });
  const Eigen::MatrixXd dense = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
  for (const int coupled : {n, 4, 0}) {
    SCOPED_TRACE(coupled);
    model.A = dense;
    for (int i = coupled; i < n; ++i) {
      model.A.row(i).setZero();
      model.A(i, i) = 0.5 + 0.05 * i;
    }
    for (const bool coupled_last_row : {false, true}) {
      if (coupled_last_row) model.A(n - 1, 0) = 0.3;
      KalmanFilter filter(n, n);
      filter.set(x, P);
      filter.predict(model, u);
      const Eigen::MatrixXd expected = model.A * P * model.A.transpose() + model.Q;
      EXPECT_LT((filter.P() - expected).norm(), 1e-13 * expected.norm());
      EXPECT_LT((filter.x() - (model.A * x + model.B * u)).norm(), 1e-13 * x.norm());
    }
  }
}

// The doubling's covariance after 2^k samples against the sample-by-sample recursion.
TEST(KalmanFilter, FilteredCovarianceByDoublingEqualsTheRecursion) {
  const NominalModel plant = testing::random_plant(8, 4, 7, 31);
  const LinearModel model{"", plant.A, plant.B, plant.C, plant.Q, {}};
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(4), y = Eigen::VectorXd::Zero(7);
  KalmanFilter filter(8, 7);
  filter.set(Eigen::VectorXd::Zero(8), plant.Q);  // the predicted covariance at the first sample
  int samples = 1;
  for (int doublings = 0; doublings <= 10; ++doublings) {
    for (; samples < (1 << doublings); ++samples) {
      filter.update(plant.C, plant.R, y);
      filter.predict(model, u);
    }
    KalmanFilter last = filter;
    last.update(plant.C, plant.R, y);
    const Eigen::MatrixXd doubled = filtered_covariance(plant.A, plant.C, plant.Q, plant.R, doublings);
    EXPECT_LT((doubled - last.P()).norm(), 1e-10 * last.P().norm()) << doublings << " doublings";
  }
  EXPECT_THROW(filtered_covariance(plant.A, plant.C, plant.Q, plant.R, -1), std::invalid_argument);
}

}  // namespace
}  // namespace b747::fdi
