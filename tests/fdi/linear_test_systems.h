// Seeded linear test plants, noise and excitation for the classifier's unit tests.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <random>

#include "fdi/discretize.h"
#include "fdi/fault_models.h"
#include "normal.h"

namespace b747::fdi::testing {

using ::b747::test::Normal;

inline constexpr double kDt = 0.1;

// A random stable continuous plant (eigenvalues left of −0.3/s) sampled at 10 Hz with a ZOH,
// with process noise q per state and sensor noise r per output.
inline NominalModel random_plant(Eigen::Index n, Eigen::Index m, Eigen::Index p,
                                 std::uint64_t seed, double q = 0.02, double r = 0.01) {
  Normal normal(seed);
  Eigen::MatrixXd Ac = normal.matrix(n, n) / std::sqrt(static_cast<double>(n));
  const double max_real = Ac.eigenvalues().real().maxCoeff();
  Ac -= (max_real + 0.3) * Eigen::MatrixXd::Identity(n, n);
  const DiscreteSystem d = discretize_zoh(Ac, normal.matrix(n, m), kDt);
  NominalModel model;
  model.A = d.A;
  model.B = d.B;
  model.C = normal.matrix(p, n);
  model.Q = q * q * Eigen::MatrixXd::Identity(n, n);
  model.R = r * r * Eigen::MatrixXd::Identity(p, p);
  model.u_op = Eigen::VectorXd::Zero(m);
  model.y_op = Eigen::VectorXd::Zero(p);
  model.P0 = 0.01 * Eigen::MatrixXd::Identity(n, n);
  return model;
}

// Each input holds a random level (std `amplitude`) for 5..30 samples: persistent excitation
// resembling a controller's step-wise commands.
class StepExcitation {
 public:
  StepExcitation(Eigen::Index m, std::uint64_t seed, double amplitude = 1.0)
      : normal_(seed), amplitude_(amplitude), u_(Eigen::VectorXd::Zero(m)), hold_(m) {
    hold_.setZero();
  }
  const Eigen::VectorXd& next() {
    for (Eigen::Index i = 0; i < u_.size(); ++i) {
      if (hold_[i]-- <= 0) {
        u_[i] = amplitude_ * normal_();
        hold_[i] = 5 + static_cast<int>(normal_.engine()() % 26);
      }
    }
    return u_;
  }

 private:
  Normal normal_;
  double amplitude_;
  Eigen::VectorXd u_;
  Eigen::VectorXi hold_;
};

// Truth simulation of x⁺ = A x + B u_eff + w, y = C x + v with the plant's own Q and R.
class PlantSimulator {
 public:
  PlantSimulator(const NominalModel& plant, std::uint64_t seed)
      : plant_(plant), normal_(seed), x_(Eigen::VectorXd::Zero(plant.A.rows())),
        q_sqrt_(plant.Q.llt().matrixL()), r_sqrt_(plant.R.llt().matrixL()) {}
  // Advances one sample with the inputs that actually act (after any fault), returns y.
  Eigen::VectorXd step(const Eigen::VectorXd& u_effective) {
    x_ = plant_.A * x_ + plant_.B * u_effective + q_sqrt_ * normal_.vector(x_.size());
    return plant_.C * x_ + r_sqrt_ * normal_.vector(plant_.C.rows());
  }
  NominalModel& plant() { return plant_; }

 private:
  NominalModel plant_;
  Normal normal_;
  Eigen::VectorXd x_;
  Eigen::MatrixXd q_sqrt_, r_sqrt_;
};

}  // namespace b747::fdi::testing
