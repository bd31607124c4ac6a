// Sampling continuous linear models at the classifier rate.
#pragma once

#include <Eigen/Dense>

namespace b747::fdi {

struct DiscreteSystem {
  Eigen::MatrixXd A, B;
};

// Zero-order hold: A = e^{Ac dt}, B = ∫0^dt e^{Ac s} ds Bc, from the exponential of the block
// matrix [[Ac, Bc], [0, 0]] dt (exact for inputs held over the sample, as the controller holds
// its commands between 10 Hz ticks).
DiscreteSystem discretize_zoh(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& Bc, double dt_s);

// Van Loan: the covariance Qd = ∫0^dt e^{Ac s} Qc e^{Ac' s} ds that continuous white noise of
// spectral density Qc adds over one sample.
Eigen::MatrixXd discretize_noise(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& Qc,
                                 double dt_s);

}  // namespace b747::fdi
