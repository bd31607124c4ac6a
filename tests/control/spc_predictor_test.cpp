// The subspace predictor against independent truth: the batch Householder factor of the
// exponentially weighted data, direct least squares, the exact Kalman predictor of a plant whose
// VARX is exact, the plant's Markov parameters, and an open-loop least-squares predictor that is
// biased in closed loop.
#include "control/spc_predictor.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Jacobi>
#include <Eigen/QR>
#include <cmath>
#include <cstdio>

#include "spc_test_plants.h"

namespace b747::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using test::InnovationPlant;
using test::Normal;

SpcParams predictor_params(int p, int np, double lambda) {
  SpcParams params;
  params.past_horizon = p;
  params.prediction_horizon = np;
  params.control_horizon = 1;
  params.forgetting = lambda;
  params.growth_guard = false;
  return params;
}

struct Record {
  MatrixXd u, y;  // columns are samples
};

// Open-loop record with Gaussian inputs of std input_std.
Record simulate_open_loop(InnovationPlant plant, int samples, double input_std, Normal& normal) {
  Record rec{MatrixXd(plant.num_inputs(), samples), MatrixXd(plant.num_outputs(), samples)};
  for (int k = 0; k < samples; ++k) {
    const VectorXd e = plant.noise_std * normal.vector(plant.num_outputs());
    rec.y.col(k) = plant.output(e);
    rec.u.col(k) = input_std * normal.vector(plant.num_inputs());
    plant.advance(rec.u.col(k), e);
  }
  return rec;
}

// w_p(t) = [z_{t−p}; …; z_{t−1}], z = [u; y].
VectorXd past_window(const Record& rec, int t, int p) {
  const auto m = rec.u.rows(), l = rec.y.rows();
  VectorXd w(p * (m + l));
  for (int s = 0; s < p; ++s) {
    w.segment(s * (m + l), m) = rec.u.col(t - p + s);
    w.segment(s * (m + l) + m, l) = rec.y.col(t - p + s);
  }
  return w;
}

MatrixXd sign_normalised(MatrixXd R) {
  for (Eigen::Index c = 0; c < R.cols(); ++c)
    if (R(c, c) < 0.0) R.col(c) *= -1.0;
  return R;
}

double relative_error(const MatrixXd& a, const MatrixXd& b) { return (a - b).norm() / b.norm(); }

// Recursive factor after N updates = batch factor of
// [λ^{N/2} R₀, …, λ^{(N−k)/2} φ_k, λ^{(N−k)/2} f_k, …] where f_k are the floor columns the
// documented cyclic folds add (prior: √(δ_p(1−λ)n)·R₀(:, k mod n); ridge: √(δ_r(1−λ)n_r)·e_{k mod n_r}).
void expect_recursive_equals_batch(double prior_floor, double ridge) {
  Normal normal(11);
  const int m = 4, l = 7, p = 20, j = 1000, updates = 1200;
  const double lambda = 0.995;
  InnovationPlant plant = test::stable_plant(8, m, l, 0.95, 0.9, normal);
  plant.noise_std = 0.1;
  const Record rec = simulate_open_loop(plant, j + p + updates, 1.0, normal);

  SpcParams params = predictor_params(p, 20, lambda);
  params.prior_floor = prior_floor;
  params.ridge = ridge;
  SpcPredictor predictor(m, l, params);
  predictor.initialise(rec.u.leftCols(j + p), rec.y.leftCols(j + p));
  const MatrixXd R0 = predictor.factor();
  const int n = predictor.factor_size(), nr = predictor.regressor_size();

  std::vector<VectorXd> columns;
  for (int k = 0; k < updates; ++k) {
    const int t = j + p + k;
    const VectorXd w = past_window(rec, t, p);
    predictor.absorb(w, rec.y.col(t));
    VectorXd phi(n);
    phi << w, rec.y.col(t);
    // the columns of step k, all discounted by λ^{(N−1−k)/2} at the end
    std::vector<VectorXd> step{phi};
    if (prior_floor > 0.0) step.push_back(std::sqrt(prior_floor * (1 - lambda) * n) * R0.col(k % n));
    if (ridge > 0.0) step.push_back(std::sqrt(ridge * (1 - lambda) * nr) * VectorXd::Unit(n, k % nr));
    for (auto& c : step) columns.push_back(std::pow(lambda, 0.5 * (updates - 1 - k)) * c);
  }
  MatrixXd Wt(n + static_cast<int>(columns.size()), n);
  Wt.topRows(n) = std::pow(lambda, 0.5 * updates) * R0.transpose();
  for (size_t c = 0; c < columns.size(); ++c) Wt.row(n + static_cast<int>(c)) = columns[c].transpose();
  Eigen::HouseholderQR<MatrixXd> qr(Wt);
  const MatrixXd R_batch =
      sign_normalised(qr.matrixQR().topRows(n).triangularView<Eigen::Upper>().transpose());
  const MatrixXd R_rec = predictor.factor();

  EXPECT_LT(relative_error(R_rec, R_batch), 1e-12);
  const MatrixXd WWt = Wt.transpose() * Wt;
  EXPECT_LT(relative_error(R_rec * R_rec.transpose(), WWt), 1e-12);
  EXPECT_TRUE((R_rec.diagonal().array() >= 0.0).all());
  EXPECT_EQ(MatrixXd(R_rec.triangularView<Eigen::StrictlyUpper>()).norm(), 0.0);
  EXPECT_NEAR(predictor.effective_samples(),
              std::pow(lambda, updates) * j + (1 - std::pow(lambda, updates)) / (1 - lambda), 1e-9);
}

TEST(SpcPredictor, RecursiveUpdateEqualsBatchFactorOfWeightedData) { expect_recursive_equals_batch(0.0, 0.0); }

TEST(SpcPredictor, FloorsFoldExactlyTheDocumentedColumns) { expect_recursive_equals_batch(0.1, 1e-3); }

// Eq. 17 done the textbook way with Eigen's JacobiRotation: rows of Rᵀ are the columns of R, so
// appending the column x is appending a row, and makeGivens on (R_ii, x_i) followed by
// applyOnTheLeft zeroes x_i. The library hand-rolls the same rotations (docs/spc.md §2).
void eigen_givens_absorb(MatrixXd& Rt, const VectorXd& x, double scale) {
  const auto n = Rt.rows();
  MatrixXd work(n + 1, n);
  work.topRows(n) = scale * Rt;
  work.row(n) = x.transpose();
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::JacobiRotation<double> G;
    G.makeGivens(work(i, i), work(n, i));
    work.applyOnTheLeft(i, n, G.adjoint());
    work(n, i) = 0.0;  // round-off otherwise, which the later rotations would mix into R's upper part
  }
  Rt = work.topRows(n);
}

TEST(SpcPredictor, HandRolledRotationsEqualEigenJacobiRotation) {
  Normal normal(17);
  const int m = 2, l = 3, p = 5, j = 200, updates = 400;
  InnovationPlant plant = test::stable_plant(4, m, l, 0.9, 0.8, normal);
  plant.noise_std = 0.2;
  const Record rec = simulate_open_loop(plant, j + p + updates, 1.0, normal);
  for (const double prior_floor : {0.0, 0.1}) {
    SpcParams params = predictor_params(p, 10, 0.99);
    params.prior_floor = prior_floor;
    SpcPredictor predictor(m, l, params);
    predictor.initialise(rec.u.leftCols(j + p), rec.y.leftCols(j + p));
    const MatrixXd R0 = predictor.factor();
    const int n = predictor.factor_size();
    MatrixXd Rt = R0.transpose();
    for (int k = 0; k < updates; ++k) {
      const int t = j + p + k;
      const VectorXd w = past_window(rec, t, p);
      predictor.absorb(w, rec.y.col(t));
      VectorXd phi(n);
      phi << w, rec.y.col(t);
      eigen_givens_absorb(Rt, phi, std::sqrt(params.forgetting));
      if (prior_floor > 0.0)  // the cyclic prior fold of §1.4
        eigen_givens_absorb(Rt, std::sqrt(prior_floor * (1 - params.forgetting) * n) * R0.col(k % n), 1.0);
    }
    const MatrixXd R_eigen = sign_normalised(Rt.transpose());
    EXPECT_LT(relative_error(predictor.factor(), R_eigen), 1e-12) << "prior floor " << prior_floor;
    EXPECT_EQ(MatrixXd(R_eigen.triangularView<Eigen::StrictlyUpper>()).norm(), 0.0);
  }
}

TEST(SpcPredictor, XiIsTheLeastSquaresSolution) {
  Normal normal(5);
  const int m = 2, l = 3, p = 8, j = 600;
  InnovationPlant plant = test::stable_plant(5, m, l, 0.9, 0.9, normal);
  plant.noise_std = 0.2;
  const Record rec = simulate_open_loop(plant, j + p, 1.0, normal);
  for (bool offset : {false, true}) {
    SpcParams params = predictor_params(p, 10, 1.0);
    params.estimate_offset = offset;
    SpcPredictor predictor(m, l, params);
    predictor.initialise(rec.u, rec.y);
    const int nr = predictor.regressor_size();
    MatrixXd Zt(j, nr), Yt(j, l);
    for (int k = 0; k < j; ++k) {
      Zt.row(k).head(p * (m + l)) = past_window(rec, k + p, p).transpose();
      if (offset) Zt(k, nr - 1) = 1.0;
      Yt.row(k) = rec.y.col(k + p).transpose();
    }
    const MatrixXd xi_lstsq = Zt.colPivHouseholderQr().solve(Yt).transpose();  // eq. 10
    EXPECT_LT(relative_error(predictor.xi(), xi_lstsq), 1e-10) << "offset " << offset;
  }
}

// Ξ₀ is carried by rank-one updates; after thousands of them (data, prior floor and ridge
// columns) it must still be the least-squares solution of the current factor, R21 R11⁻¹.
TEST(SpcPredictor, RecursiveXiEqualsTheDirectSolveOfTheFactor) {
  Normal normal(13);
  const int m = 3, l = 4, p = 10, j = 400, updates = 3000;
  InnovationPlant plant = test::stable_plant(6, m, l, 0.9, 0.9, normal);
  plant.noise_std = 0.1;
  const Record rec = simulate_open_loop(plant, j + p + updates, 1.0, normal);
  for (double lambda : {0.99, 1.0}) {
    SpcParams params = predictor_params(p, 10, lambda);
    params.prior_floor = 0.1;
    params.ridge = 1e-3;
    SpcPredictor predictor(m, l, params);
    predictor.initialise(rec.u.leftCols(j + p), rec.y.leftCols(j + p));
    for (int k = 0; k < updates; ++k) {
      const int t = j + p + k;
      ASSERT_TRUE(predictor.update(past_window(rec, t, p), rec.y.col(t)));
    }
    const int nr = predictor.regressor_size();
    const MatrixXd R = predictor.factor();
    const MatrixXd xi_direct = R.topLeftCorner(nr, nr)
                                   .triangularView<Eigen::Lower>()
                                   .transpose()
                                   .solve(R.bottomLeftCorner(l, nr).transpose())
                                   .transpose();
    EXPECT_LT(relative_error(predictor.xi(), xi_direct), 1e-12) << "lambda " << lambda;
  }
}

// Ξ₀ of the plant: lag τ block (at position p − τ) is C Ã^{τ−1} [B K].
MatrixXd true_xi(const InnovationPlant& plant, int p) {
  const int m = plant.num_inputs(), l = plant.num_outputs(), q = m + l;
  const MatrixXd At = plant.A - plant.K * plant.C;
  MatrixXd BK(plant.B.rows(), q);
  BK << plant.B, plant.K;
  MatrixXd xi(l, p * q);
  MatrixXd power = MatrixXd::Identity(At.rows(), At.cols());
  for (int tau = 1; tau <= p; ++tau) {
    xi.middleCols((p - tau) * q, q) = plant.C * power * BK;
    power = At * power;
  }
  return xi;
}

// A factor whose Ξ₀ = R21 R11⁻¹ is exactly `xi` (R11 from random data, R22 = I).
MatrixXd factor_for(const MatrixXd& xi, Normal& normal) {
  const auto nr = xi.cols(), l = xi.rows();
  const MatrixXd X = normal.matrix(3 * nr, nr);
  const MatrixXd R11 = (X.transpose() * X).llt().matrixL();
  MatrixXd R = MatrixXd::Zero(nr + l, nr + l);
  R.topLeftCorner(nr, nr) = R11;
  R.bottomLeftCorner(l, nr) = xi * R11;
  R.bottomRightCorner(l, l).setIdentity();
  return R;
}

TEST(SpcPredictor, EqualsKalmanPredictorWhenTheVarxIsExact) {
  Normal normal(3);
  const int nx = 6, m = 3, l = 2, p = 20, np = 50;
  InnovationPlant plant = test::nilpotent_plant(nx, m, l, normal);
  plant.noise_std = 0.5;
  SpcPredictor predictor(m, l, predictor_params(p, np, 0.999));
  const MatrixXd xi = true_xi(plant, p);
  predictor.initialise_from_factor(factor_for(xi, normal), 1000.0);
  EXPECT_LT(relative_error(predictor.xi(), xi), 1e-12);

  // Λ's blocks are the plant's Markov parameters h_d = C A^{d−1} B (D = 0), also for d > p.
  const MatrixXd h_true = plant.markov(np);
  EXPECT_LT(relative_error(predictor.markov(), h_true), 1e-12);
  EXPECT_LT(relative_error(predictor.markov().topRows(l), plant.C * plant.B), 1e-12);
  EXPECT_LT(relative_error(predictor.markov().middleRows(l, l), plant.C * plant.A * plant.B), 1e-12);

  // Run the plant; the state of the innovation model is exactly the Kalman predictor state.
  const int t = 60;
  Record rec{MatrixXd(m, t + 1), MatrixXd(l, t + 1)};
  for (int k = 0; k <= t; ++k) {
    const VectorXd e = plant.noise_std * normal.vector(l);
    rec.y.col(k) = plant.output(e);
    if (k == t) break;
    rec.u.col(k) = normal.vector(m);
    plant.advance(rec.u.col(k), e);
  }
  const MatrixXd u_future = normal.matrix(m, np);  // u_t … u_{t+N_p−1}
  // Kalman: x̂_{t+1} = (A − KC) x_t + B u_t + K y_t, then x̂⁺ = A x̂ + B u.
  VectorXd x_hat = (plant.A - plant.K * plant.C) * plant.x + plant.B * u_future.col(0) + plant.K * rec.y.col(t);
  VectorXd y_kalman(np * l);
  for (int r = 1; r <= np; ++r) {
    y_kalman.segment((r - 1) * l, l) = plant.C * x_hat;
    if (r < np) x_hat = plant.A * x_hat + plant.B * u_future.col(r);
  }
  // Predictor: free response of the window + block-Toeplitz Λ u_f.
  rec.u.col(t).setConstant(1e6);  // the u part of the last block must be ignored
  VectorXd y_free(np * l);
  predictor.free_response(past_window(rec, t + 1, p), y_free);
  VectorXd y_pred = y_free;
  for (int r = 1; r <= np; ++r)
    for (int s = 0; s < r; ++s)
      y_pred.segment((r - 1) * l, l) += predictor.markov().middleRows((r - s - 1) * l, l) * u_future.col(s);
  EXPECT_LT((y_pred - y_kalman).norm() / y_kalman.norm(), 1e-12);
}

TEST(SpcPredictor, MarkovErrorFallsWithTheNumberOfColumns) {
  Normal normal(7);
  const int m = 2, l = 2, p = 20, np = 20;
  InnovationPlant plant = test::stable_plant(4, m, l, 0.9, 0.7, normal);
  plant.noise_std = 0.3;
  const MatrixXd h_true = plant.markov(np);
  const Record rec = simulate_open_loop(plant, 32000 + p, 1.0, normal);
  double previous = INFINITY;
  for (int j : {500, 4000, 32000}) {
    SpcPredictor predictor(m, l, predictor_params(p, np, 1.0));
    predictor.initialise(rec.u.leftCols(j + p), rec.y.leftCols(j + p));
    const double error = relative_error(predictor.markov(), h_true);
    std::printf("Markov error at j = %d: %.4g", j, error);
    if (std::isfinite(previous)) std::printf(" (%.3f × that at j/8)", error / previous);
    std::printf("\n");
    // Theory: the error falls like 1/√j, a ratio of 1/√8 ≈ 0.35 per step; the seeds give 0.33.
    EXPECT_LT(error, 0.45 * previous) << "j = " << j;
    previous = error;
  }
  EXPECT_LT(previous, 0.03);
}

// Closed loop u_k = −F y_k + dither with noise: the VARX Markov estimate is unbiased, while the
// open-loop least-squares f-step predictor (Y_f = L_w W_p + L_u U_f, L_u lower block-triangular
// including the diagonal) is biased because future inputs correlate with future noise.
TEST(SpcPredictor, ClosedLoopVarxIsUnbiasedWhileOpenLoopLeastSquaresIsNot) {
  Normal normal(21);
  const int m = 2, l = 2, p = 15, f = 8, j = 8000;
  // The first random plant on which u = −g (CB)⁺ y with g = 0.6 is a stable, strong feedback.
  InnovationPlant plant;
  MatrixXd F;
  do {
    plant = test::stable_plant(4, m, l, 0.9, 0.7, normal);
    F = 0.6 * (plant.C * plant.B).completeOrthogonalDecomposition().pseudoInverse();
  } while (test::spectral_radius(plant.A - plant.B * F * plant.C) > 0.9);
  plant.noise_std = 1.0;
  const int samples = j + p + f;
  Record rec{MatrixXd(m, samples), MatrixXd(l, samples)};
  for (int k = 0; k < samples; ++k) {
    const VectorXd e = plant.noise_std * normal.vector(l);
    rec.y.col(k) = plant.output(e);
    rec.u.col(k) = -F * rec.y.col(k) + 0.5 * normal.vector(m);
    plant.advance(rec.u.col(k), e);
  }
  const MatrixXd h_true = plant.markov(f);

  SpcPredictor predictor(m, l, predictor_params(p, f, 1.0));
  predictor.initialise(rec.u.leftCols(j + p), rec.y.leftCols(j + p));
  const double varx_error = relative_error(predictor.markov(), h_true);

  MatrixXd h_open_loop(f * l, m);
  for (int d = 1; d <= f; ++d) {
    const int cols = p * (m + l) + (d + 1) * m;
    MatrixXd X(j, cols), Y(j, l);
    for (int k = 0; k < j; ++k) {
      const int t = k + p;
      X.row(k).head(p * (m + l)) = past_window(rec, t, p).transpose();
      for (int s = 0; s <= d; ++s) X.row(k).segment(p * (m + l) + s * m, m) = rec.u.col(t + s).transpose();
      Y.row(k) = rec.y.col(t + d).transpose();
    }
    const MatrixXd L = X.householderQr().solve(Y).transpose();
    h_open_loop.middleRows((d - 1) * l, l) = L.middleCols(p * (m + l), m);  // coefficient of u_t
  }
  const double open_loop_error = relative_error(h_open_loop, h_true);
  RecordProperty("varx_markov_error", std::to_string(varx_error));
  RecordProperty("open_loop_markov_error", std::to_string(open_loop_error));
  EXPECT_LT(varx_error, 0.05);
  EXPECT_GT(open_loop_error, 0.25);
  EXPECT_GT(open_loop_error, 5.0 * varx_error);
}

}  // namespace
}  // namespace b747::control
