// A Kalman filter matched to one model of the bank. Sized at construction: predict() and
// update() do not allocate.
#pragma once

#include <Eigen/Dense>

#include "fdi/linear_model.h"

namespace b747::fdi {

// The filtered covariance P of the stationary filter for x⁺ = A x + w, y = C x + v, by iterating
// the Riccati recursion from Q to convergence (relative 1e-12, at most 10 000 steps): a
// starting covariance that is already consistent with the noise. Throws std::runtime_error if it
// does not converge (an undetectable unstable mode).
Eigen::MatrixXd steady_state_covariance(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C,
                                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

class KalmanFilter {
 public:
  KalmanFilter(Eigen::Index num_states, Eigen::Index num_outputs);

  void set(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::MatrixXd>& P);
  // x⁻ = A x + B u, P⁻ = A P A' + Q.
  void predict(const LinearModel& model, const Eigen::Ref<const Eigen::VectorXd>& u);
  // Measurement update with the Joseph form (keeps P symmetric positive definite with tiny R).
  void update(const Eigen::MatrixXd& C, const Eigen::MatrixXd& R,
              const Eigen::Ref<const Eigen::VectorXd>& y);

  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::MatrixXd& P() const { return P_; }
  // Of the last update: r = y − C x⁻, S = C P⁻ C' + R, r' S⁻¹ r and ln N(r; 0, S).
  const Eigen::VectorXd& innovation() const { return r_; }
  const Eigen::MatrixXd& innovation_covariance() const { return S_; }
  double nis() const { return nis_; }
  double log_likelihood() const { return log_likelihood_; }

 private:
  Eigen::VectorXd x_;
  Eigen::MatrixXd P_;
  // Workspace.
  Eigen::VectorXd xn_, r_, whitened_;
  Eigen::MatrixXd nn_, nn2_, CP_, S_, K_, KR_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  double nis_ = 0, log_likelihood_ = 0;
};

}  // namespace b747::fdi
