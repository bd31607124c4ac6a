#include "fdi/kalman_filter.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace b747::fdi {

Eigen::MatrixXd filtered_covariance(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C,
                                    const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, int steps) {
  const LinearModel model{"", A, Eigen::MatrixXd::Zero(A.rows(), 1), C, Q, {}};
  KalmanFilter filter(A.rows(), C.rows());
  filter.set(Eigen::VectorXd::Zero(A.rows()), Q);
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(1), y = Eigen::VectorXd::Zero(C.rows());
  for (int k = 0; k < steps; ++k) {
    filter.predict(model, u);
    filter.update(C, R, y);
  }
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
      K_(num_states, num_outputs),
      KR_(num_states, num_outputs),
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
  nn_.noalias() = model.A * P_;
  P_.noalias() = nn_ * model.A.transpose();
  P_ += model.Q;
}

void KalmanFilter::update(const Eigen::MatrixXd& C, const Eigen::MatrixXd& R,
                          const Eigen::Ref<const Eigen::VectorXd>& y) {
  r_ = y;
  r_.noalias() -= C * x_;
  CP_.noalias() = C * P_;
  S_ = R;
  S_.noalias() += CP_ * C.transpose();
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
  llt_.solveInPlace(CP_);
  K_ = CP_.transpose();
  x_.noalias() += K_ * r_;
  // Joseph form: P = (I − K C) P (I − K C)' + K R K'.
  nn_.setIdentity();
  nn_.noalias() -= K_ * C;
  nn2_.noalias() = nn_ * P_;
  P_.noalias() = nn2_ * nn_.transpose();
  KR_.noalias() = K_ * R;
  P_.noalias() += KR_ * K_.transpose();
  nn_ = P_.transpose();
  P_ += nn_;
  P_ *= 0.5;
}

}  // namespace b747::fdi
