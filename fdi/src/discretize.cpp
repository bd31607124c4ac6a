#include "fdi/discretize.h"

#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace b747::fdi {

DiscreteSystem discretize_zoh(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& Bc, double dt_s) {
  const Eigen::Index n = Ac.rows(), m = Bc.cols();
  if (Ac.cols() != n || Bc.rows() != n || !(dt_s > 0)) {
    throw std::invalid_argument("discretize_zoh: Ac must be square, Bc n rows, dt > 0");
  }
  Eigen::MatrixXd block = Eigen::MatrixXd::Zero(n + m, n + m);
  block.topLeftCorner(n, n) = Ac * dt_s;
  block.topRightCorner(n, m) = Bc * dt_s;
  const Eigen::MatrixXd phi = block.exp();
  return {phi.topLeftCorner(n, n), phi.topRightCorner(n, m)};
}

Eigen::MatrixXd discretize_noise(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& Qc,
                                 double dt_s) {
  const Eigen::Index n = Ac.rows();
  if (Ac.cols() != n || Qc.rows() != n || Qc.cols() != n || !(dt_s > 0)) {
    throw std::invalid_argument("discretize_noise: Ac, Qc must be n x n, dt > 0");
  }
  // exp([[-Ac, Qc], [0, Ac']] dt) = [[., F12], [0, F22]] with Qd = F22' F12.
  Eigen::MatrixXd block = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  block.topLeftCorner(n, n) = -Ac * dt_s;
  block.topRightCorner(n, n) = Qc * dt_s;
  block.bottomRightCorner(n, n) = Ac.transpose() * dt_s;
  const Eigen::MatrixXd phi = block.exp();
  const Eigen::MatrixXd Qd = phi.bottomRightCorner(n, n).transpose() * phi.topRightCorner(n, n);
  return 0.5 * (Qd + Qd.transpose());
}

}  // namespace b747::fdi
