// SpcMoveResponse against the dense G of eq. 21, built here from its definition
// (ŷ_{t+r} − y_free = Σ_{s<r} h_{r−s} u_{t+s}, u_{t+s} = ū_{min(s, N_c−1)}): GᵀQG, GᵀQe, Gx, the rows
// of G and the step response agree to round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "control/spc_move_response.h"
#include "spc_test_plants.h"

namespace b747::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd dense_prediction_matrix(const MatrixXd& h, int m, int l, int np, int nc) {
  MatrixXd G = MatrixXd::Zero(np * l, nc * m);
  for (int r = 1; r <= np; ++r)
    for (int s = 0; s < r; ++s) G.block((r - 1) * l, std::min(s, nc - 1) * m, l, m) += h.middleRows((r - s - 1) * l, l);
  return G;
}

double relative_error(const MatrixXd& a, const MatrixXd& b) { return (a - b).norm() / b.norm(); }

struct Size {
  int m, l, np, nc;
  std::vector<double> q;
};

TEST(SpcMoveResponse, EqualsTheDensePredictionMatrix) {
  const std::vector<Size> sizes = {
      {4, 7, 50, 5, {1, 10, 0, 0.5, 0, 4, 0}},  // the benchmark's sizes and weights
      {7, 7, 20, 5, {1, 10, 0, 0.5, 0, 4, 0}},
      {7, 7, 50, 5, {2, 1, 1, 1, 1, 1, 3}},     // every output weighted
      {3, 2, 9, 1, {1, 0}},                     // only the held move
      {2, 3, 6, 6, {0, 5, 1}},                  // N_c = N_p
      {5, 4, 12, 3, {0.5, 0, 2, 1}},            // m not a multiple of the tile
  };
  test::Normal normal(2024u);
  for (const Size& z : sizes) {
    SCOPED_TRACE("m " + std::to_string(z.m) + " l " + std::to_string(z.l) + " N_p " + std::to_string(z.np) +
                 " N_c " + std::to_string(z.nc));
    const int nu = z.nc * z.m;
    const VectorXd q = Eigen::Map<const VectorXd>(z.q.data(), z.l);
    // Markov parameters that decay like a stable plant's, so the step response does not dominate.
    MatrixXd h = normal.matrix(z.np * z.l, z.m);
    for (int d = 0; d < z.np; ++d) h.middleRows(d * z.l, z.l) *= std::pow(0.9, d);
    const MatrixXd G = dense_prediction_matrix(h, z.m, z.l, z.np, z.nc);

    SpcMoveResponse response(z.m, z.l, z.np, z.nc, q);
    response.set_markov(h);

    MatrixXd H0 = normal.matrix(nu, nu);
    H0 = (H0 + H0.transpose()).eval();
    MatrixXd H = MatrixXd::Constant(nu, nu, 7.0);
    response.add_gram(H0, H);
    const MatrixXd H_dense = H0 + G.transpose() * q.replicate(z.np, 1).asDiagonal() * G;
    const MatrixXd lower = H.triangularView<Eigen::Lower>(), lower_dense = H_dense.triangularView<Eigen::Lower>();
    EXPECT_LT(relative_error(lower, lower_dense), 1e-12);
    for (int k = 0; k < z.nc; ++k)  // the diagonal blocks are written whole
      EXPECT_LT(relative_error(H.block(k * z.m, k * z.m, z.m, z.m), H_dense.block(k * z.m, k * z.m, z.m, z.m)), 1e-12);

    const VectorXd e = normal.vector(z.np * z.l);
    VectorXd g(nu);
    response.weighted_gradient(e, g);
    EXPECT_LT(relative_error(g, G.transpose() * q.replicate(z.np, 1).asDiagonal() * e), 1e-12);

    const VectorXd x = normal.vector(nu), y0 = normal.vector(z.np * z.l);
    VectorXd y = y0;
    response.add_response(x, y);
    EXPECT_LT(relative_error(y, y0 + G * x), 1e-12);

    MatrixXd band = MatrixXd::Zero(z.np * z.l + 3, nu + 2);  // into a block of a larger matrix
    response.set_bounded_outputs(Eigen::VectorXi::LinSpaced(z.l, 0, z.l - 1));
    response.write_band(band.block(2, 1, z.np * z.l, nu));
    EXPECT_LT(relative_error(band.block(2, 1, z.np * z.l, nu), G), 1e-12);
    EXPECT_EQ(band.topRows(2).squaredNorm() + band.bottomRows(1).squaredNorm() + band.col(0).squaredNorm() +
                  band.col(nu + 1).squaredNorm(), 0.0);

    // some outputs, out of order, set before new Markov parameters: the rows of G at those
    // outputs, step by step
    Eigen::VectorXi some(2);
    some << z.l - 1, 0;
    response.set_bounded_outputs(some);
    response.set_markov(h);
    MatrixXd rows = MatrixXd::Zero(z.np * 2, nu), rows_dense(z.np * 2, nu);
    response.write_band(rows);
    for (int r = 0; r < z.np; ++r)
      for (int c = 0; c < 2; ++c) rows_dense.row(r * 2 + c) = G.row(r * z.l + some(c));
    EXPECT_LT(relative_error(rows, rows_dense), 1e-12);

    const MatrixXd held = dense_prediction_matrix(h, z.m, z.l, z.np, 1);  // one move held throughout
    EXPECT_LT(relative_error(response.step_response(), held), 1e-12);
  }
}

// Inputs held as dead have no moves: every term is that of the columns of G of the live inputs
// (move j of live input i at column j·m_live + i), and the step response keeps every input.
TEST(SpcMoveResponse, LiveInputsKeepTheirColumnsOfTheDensePredictionMatrix) {
  const int m = 7, l = 7, np = 50, nc = 5;
  const VectorXd q = (VectorXd(l) << 1, 10, 0, 0.5, 0, 4, 0).finished();
  test::Normal normal(77u);
  MatrixXd h = normal.matrix(np * l, m);
  for (int d = 0; d < np; ++d) h.middleRows(d * l, l) *= std::pow(0.9, d);
  const MatrixXd G = dense_prediction_matrix(h, m, l, np, nc);
  Eigen::VectorXi live(5);
  live << 0, 2, 3, 5, 6;
  const int ml = 5, nu = nc * ml;
  MatrixXd G_live(np * l, nu);
  for (int j = 0; j < nc; ++j)
    for (int i = 0; i < ml; ++i) G_live.col(j * ml + i) = G.col(j * m + live(i));

  SpcMoveResponse response(m, l, np, nc, q);
  Eigen::VectorXi bounded(2);
  bounded << 1, 5;
  response.set_bounded_outputs(bounded);
  response.set_live_inputs(live);
  response.set_markov(h);
  EXPECT_EQ(response.num_moves(), nu);

  MatrixXd H0 = normal.matrix(nu, nu);
  H0 = (H0 + H0.transpose()).eval();
  MatrixXd H = H0;
  response.add_gram(H0, H);
  const MatrixXd H_dense = H0 + G_live.transpose() * q.replicate(np, 1).asDiagonal() * G_live;
  const MatrixXd lower = H.triangularView<Eigen::Lower>(), lower_dense = H_dense.triangularView<Eigen::Lower>();
  EXPECT_LT(relative_error(lower, lower_dense), 1e-12);

  const VectorXd e = normal.vector(np * l);
  VectorXd g(nu);
  response.weighted_gradient(e, g);
  EXPECT_LT(relative_error(g, G_live.transpose() * q.replicate(np, 1).asDiagonal() * e), 1e-12);

  const VectorXd x = normal.vector(nu), y0 = normal.vector(np * l);
  VectorXd y = y0;
  response.add_response(x, y);
  EXPECT_LT(relative_error(y, y0 + G_live * x), 1e-12);

  MatrixXd rows = MatrixXd::Zero(np * 2, nu), rows_dense(np * 2, nu);
  response.write_band(rows);
  for (int r = 0; r < np; ++r)
    for (int c = 0; c < 2; ++c) rows_dense.row(r * 2 + c) = G_live.row(r * l + bounded(c));
  EXPECT_LT(relative_error(rows, rows_dense), 1e-12);

  EXPECT_LT(relative_error(response.step_response(), dense_prediction_matrix(h, m, l, np, 1)), 1e-12);

  // every input live again: the whole of G
  response.set_live_inputs(Eigen::VectorXi::LinSpaced(m, 0, m - 1));
  response.set_markov(h);
  VectorXd g_all(nc * m);
  response.weighted_gradient(e, g_all);
  EXPECT_LT(relative_error(g_all, G.transpose() * q.replicate(np, 1).asDiagonal() * e), 1e-12);
  EXPECT_THROW(response.set_live_inputs(Eigen::VectorXi::Constant(1, m)), std::invalid_argument);
  EXPECT_THROW(response.set_live_inputs(Eigen::VectorXi::Zero(m + 1)), std::invalid_argument);
}

TEST(SpcMoveResponse, RejectsBadSizes) {
  const VectorXd q = VectorXd::Ones(3);
  EXPECT_THROW(SpcMoveResponse(2, 3, 5, 6, q), std::invalid_argument);
  EXPECT_THROW(SpcMoveResponse(2, 4, 5, 2, q), std::invalid_argument);
  EXPECT_THROW(SpcMoveResponse(2, 3, 5, 2, -q), std::invalid_argument);
  SpcMoveResponse response(2, 3, 5, 2, q);
  EXPECT_THROW(response.set_markov(MatrixXd::Zero(14, 2)), std::invalid_argument);
  EXPECT_THROW(response.set_bounded_outputs(Eigen::VectorXi::Constant(1, 3)), std::invalid_argument);
  response.set_bounded_outputs(Eigen::VectorXi::Constant(2, 0));
  MatrixXd band = MatrixXd::Zero(5, 4);
  EXPECT_THROW(response.write_band(band), std::invalid_argument);  // needs N_p·k = 10 rows
}

}  // namespace
}  // namespace b747::control
