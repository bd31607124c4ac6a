// A Kalman filter matched to one model of the bank. Sized at construction: predict() and
// update() do not allocate.
#pragma once

#include <Eigen/Dense>

#include "fdi/linear_model.h"

namespace b747::fdi {

// The filtered covariance P after 2^doublings samples of the Riccati recursion for x⁺ = A x + w,
// y = C x + v, from a predicted covariance of Q at the first sample: a starting covariance
// consistent with the noise. Computed by doubling: 2^9 samples take nine steps. (On
// the 747 model the recursion does not settle to 1e-10 even after 10 000 steps: the relative
// change stays ~1e-7 per step, a weakly observable direction, so a fixed horizon is used.)
Eigen::MatrixXd filtered_covariance(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C,
                                    const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, int doublings);

class KalmanFilter {
 public:
  KalmanFilter(Eigen::Index num_states, Eigen::Index num_outputs);

  void set(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::MatrixXd>& P);
  // x⁻ = A x + B u, P⁻ = A P A' + Q.
  void predict(const LinearModel& model, const Eigen::Ref<const Eigen::VectorXd>& u);
  // The same with a known increment of the state: x⁻ = A x + B u + known.
  void predict(const LinearModel& model, const Eigen::Ref<const Eigen::VectorXd>& u,
               const Eigen::Ref<const Eigen::VectorXd>& known);
  // Measurement update in the Joseph form, multiplied out: like the Joseph form, first-order
  // insensitive to the gain's rounding, and P kept symmetric. It cancels terms of the size of P,
  // so in a tiny-noise sensor's direction the posterior variance is good to ~1e-3 of R there.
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
  Eigen::MatrixXd nn_, nn2_, CP_, S_, Kt_, W_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  double nis_ = 0, log_likelihood_ = 0;
};

}  // namespace b747::fdi
