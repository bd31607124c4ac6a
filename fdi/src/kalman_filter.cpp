#include "fdi/kalman_filter.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace b747::fdi {

namespace {

// The number of leading rows of A that couple states: every row after them has its diagonal
// entry alone (the bank's servo lags, gusts and fault parameters evolve on their own).
Eigen::Index coupled_rows(const Eigen::MatrixXd& A) {
  Eigen::Index rows = A.rows();
  while (rows > 0) {
    const Eigen::Index i = rows - 1;
    if ((A.row(i).head(i).array() != 0.0).any() || (A.row(i).tail(A.cols() - i - 1).array() != 0.0).any()) break;
    rows = i;
  }
  return rows;
}

// The number of leading columns of C that hold a nonzero entry.
Eigen::Index observed_columns(const Eigen::MatrixXd& C) {
  Eigen::Index cols = C.cols();
  while (cols > 0 && (C.col(cols - 1).array() == 0.0).all()) --cols;
  return cols;
}

}  // namespace

Eigen::MatrixXd filtered_covariance(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C,
                                    const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, int doublings) {
  if (doublings < 0 || doublings > 30) throw std::invalid_argument("filtered_covariance: doublings out of 0..30");
  // The predicted covariance obeys Π⁺ = A Π (I + G Π)⁻¹ A' + Q with G = C' R⁻¹ C. The doubling
  // algorithm composes that map with itself: after step k, H is Π after 2^k samples from Π = 0.
  const Eigen::Index n = A.rows();
  Eigen::MatrixXd alpha = A.transpose();
  Eigen::MatrixXd G = C.transpose() * R.llt().solve(C);
  Eigen::MatrixXd H = Q;
  for (int k = 0; k < doublings; ++k) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Eigen::MatrixXd::Identity(n, n) + G * H);
    const Eigen::MatrixXd alpha_solved = lu.solve(alpha), G_solved = lu.solve(G);
    Eigen::MatrixXd G_next = G + alpha * G_solved * alpha.transpose();
    Eigen::MatrixXd H_next = H + alpha.transpose() * H * alpha_solved;
    alpha = alpha * alpha_solved;
    G = 0.5 * (G_next + G_next.transpose());
    H = 0.5 * (H_next + H_next.transpose());
  }
  KalmanFilter filter(n, C.rows());
  filter.set(Eigen::VectorXd::Zero(n), H);
  filter.update(C, R, Eigen::VectorXd::Zero(C.rows()));
  return filter.P();
}

KalmanFilter::KalmanFilter(Eigen::Index num_states, Eigen::Index num_outputs)
    : x_(Eigen::VectorXd::Zero(num_states)),
      P_(Eigen::MatrixXd::Identity(num_states, num_states)),
      xn_(num_states),
      r_(Eigen::VectorXd::Zero(num_outputs)),
      whitened_(num_outputs),
      nn_(num_states, num_states),
      nn2_(num_states, num_states),
      CP_(num_outputs, num_states),
      S_(Eigen::MatrixXd::Identity(num_outputs, num_outputs)),
      Kt_(num_outputs, num_states),
      W_(num_outputs, num_states),
      llt_(num_outputs) {
  llt_.compute(S_);  // sets the decomposition's status, which copying the filter reads
}

void KalmanFilter::set(const Eigen::Ref<const Eigen::VectorXd>& x,
                       const Eigen::Ref<const Eigen::MatrixXd>& P) {
  x_ = x;
  P_ = P;
}

void KalmanFilter::predict(const LinearModel& model, const Eigen::Ref<const Eigen::VectorXd>& u) {
  xn_.noalias() = model.A * x_;
  xn_.noalias() += model.B * u;
  x_ = xn_;
  // A P A' with the uncoupled rows as a diagonal: the same sums as the full products (their
  // other terms are exact zeros) at under half the cost on the bank's 10 coupled of 25 states.
  const Eigen::Index n = model.A.rows(), coupled = coupled_rows(model.A), own = n - coupled;
  const auto a_own = model.A.diagonal().tail(own).asDiagonal();
  nn_.topRows(coupled).noalias() = model.A.topRows(coupled) * P_;
  nn_.bottomRows(own).noalias() = a_own * P_.bottomRows(own);
  P_.leftCols(coupled).noalias() = nn_ * model.A.topRows(coupled).transpose();
  P_.rightCols(own).noalias() = nn_.rightCols(own) * a_own;
  P_ += model.Q;
}

void KalmanFilter::predict(const LinearModel& model, const Eigen::Ref<const Eigen::VectorXd>& u,
                           const Eigen::Ref<const Eigen::VectorXd>& known) {
  predict(model, u);
  x_ += known;
}

void KalmanFilter::update(const Eigen::MatrixXd& C, const Eigen::MatrixXd& R,
                          const Eigen::Ref<const Eigen::VectorXd>& y) {
  r_ = y;
  r_.noalias() -= C * x_;
  // The outputs see only the leading states (the bank's rigid ones): C's other columns are zero.
  const Eigen::Index seen = observed_columns(C);
  CP_.noalias() = C.leftCols(seen) * P_.topRows(seen);
  S_ = R;
  S_.noalias() += CP_.leftCols(seen) * C.leftCols(seen).transpose();
  llt_.compute(S_);
  if (llt_.info() != Eigen::Success) {
    throw std::runtime_error("KalmanFilter: innovation covariance not positive definite");
  }
  whitened_ = r_;
  llt_.matrixL().solveInPlace(whitened_);
  nis_ = whitened_.squaredNorm();
  double log_det_S = 0;
  const Eigen::MatrixXd& L = llt_.matrixLLT();
  for (Eigen::Index i = 0; i < L.rows(); ++i) log_det_S += 2 * std::log(L(i, i));
  const auto p = static_cast<double>(r_.size());
  log_likelihood_ = -0.5 * (nis_ + log_det_S + p * std::log(2 * std::numbers::pi));

  // K' = S⁻¹ C P (S and P symmetric).
  Kt_ = CP_;
  llt_.solveInPlace(Kt_);
  x_.noalias() += Kt_.transpose() * r_;
  // The Joseph form (I − K C) P (I − K C)' + K R K', multiplied out, is P − K C P − (K C P)' + K S K'
  // for any gain K: a rounded K still errs only to second order in P. Written P + D + D' with
  // D = K (½ S K' − C P), it costs an n·p² and an n²·p product where the Joseph form takes two n³.
  W_.noalias() = S_ * Kt_;
  W_ *= 0.5;
  W_ -= CP_;
  nn_.noalias() = Kt_.transpose() * W_;
  nn2_ = nn_ + nn_.transpose();
  P_ += nn2_;
  nn_ = P_.transpose();
  P_ += nn_;
  P_ *= 0.5;
}

}  // namespace b747::fdi
