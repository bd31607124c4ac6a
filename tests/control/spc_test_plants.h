// Test plants for the SPC tests: innovation-form LTI systems (paper eqs. 3-4 with D = 0)
// and helpers that build exact reference quantities.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdint>
#include <random>

#include "normal.h"

namespace b747::control::test {

using ::b747::test::Normal;

inline double spectral_radius(const Eigen::MatrixXd& A) {
  return A.eigenvalues().cwiseAbs().maxCoeff();
}

// x⁺ = A x + B u + K e, y = C x + e, e ~ N(0, noise_std² I).
struct InnovationPlant {
  Eigen::MatrixXd A, B, C, K;
  Eigen::VectorXd x;
  double noise_std = 0.0;

  int num_inputs() const { return static_cast<int>(B.cols()); }
  int num_outputs() const { return static_cast<int>(C.rows()); }
  // Output at the current time with innovation e; then advance with input u.
  Eigen::VectorXd output(const Eigen::VectorXd& e) const { return C * x + e; }
  void advance(const Eigen::VectorXd& u, const Eigen::VectorXd& e) { x = A * x + B * u + K * e; }
  // h_d = C A^{d−1} B, stacked (horizon·l × m).
  Eigen::MatrixXd markov(int horizon) const {
    Eigen::MatrixXd h(horizon * C.rows(), B.cols());
    Eigen::MatrixXd AB = B;
    for (int d = 1; d <= horizon; ++d) {
      h.middleRows((d - 1) * C.rows(), C.rows()) = C * AB;
      AB = A * AB;
    }
    return h;
  }
};

// A − KC strictly lower triangular (nilpotent): the VARX of order p ≥ nx is exact.
inline InnovationPlant nilpotent_plant(int nx, int m, int l, Normal& normal) {
  InnovationPlant plant;
  Eigen::MatrixXd N = 0.5 * normal.matrix(nx, nx);
  N = N.triangularView<Eigen::StrictlyLower>();
  plant.C = normal.matrix(l, nx);
  plant.K = 0.3 * normal.matrix(nx, l);
  plant.B = normal.matrix(nx, m);
  plant.A = N + plant.K * plant.C;
  plant.x = Eigen::VectorXd::Zero(nx);
  return plant;
}

// A random stable plant with ρ(A) = rho_a and a stable predictor ρ(A − KC) ≤ rho_predictor_max.
inline InnovationPlant stable_plant(int nx, int m, int l, double rho_a, double rho_predictor_max,
                                    Normal& normal) {
  for (;;) {
    InnovationPlant plant;
    Eigen::MatrixXd A = normal.matrix(nx, nx);
    plant.A = A * (rho_a / spectral_radius(A));
    plant.B = normal.matrix(nx, m);
    plant.C = normal.matrix(l, nx);
    plant.K = 0.2 * normal.matrix(nx, l);
    plant.x = Eigen::VectorXd::Zero(nx);
    if (spectral_radius(plant.A - plant.K * plant.C) <= rho_predictor_max) return plant;
  }
}

// Random binary sequence with a mean hold of `hold` samples, amplitude ±amplitude.
class BinaryNoise {
 public:
  BinaryNoise(int size, double amplitude, int hold, std::uint64_t seed)
      : value_(Eigen::VectorXd::Constant(size, amplitude)), amplitude_(amplitude), hold_(hold),
        engine_(seed) {}
  const Eigen::VectorXd& next() {
    for (Eigen::Index i = 0; i < value_.size(); ++i)
      if (engine_() % static_cast<std::uint64_t>(hold_) == 0) value_(i) = -value_(i);
    return value_;
  }
  double amplitude() const { return amplitude_; }

 private:
  Eigen::VectorXd value_;
  double amplitude_;
  int hold_;
  std::mt19937_64 engine_;
};

}  // namespace b747::control::test
