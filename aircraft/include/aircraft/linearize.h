// Numerical linearisation of the plant about a trim: x' = A x + B u, y = C x + D u with the state
// [u v w p q r phi theta psi x_north y_east h] plus the 30 servo positions, u the 30 commands and
// y the Table 2 outputs. Central differences, each column checked against half the step.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aircraft/plant.h"

namespace b747::aircraft {

inline constexpr std::size_t kNumRigidStates = 12;
inline constexpr std::size_t kNumLinearStates = kNumRigidStates + kNumControls;

struct LinearModel {
  Eigen::MatrixXd A, B, C, D;
  std::vector<std::string> state_names, input_names, output_names;
  Eigen::VectorXd operating_point;  // the state above at which A, B, C, D were taken
  double V_tas_mps = 0;            // of the operating point, to scale velocity perturbations
  double max_step_disagreement = 0;  // largest |J(h) - J(h/2)| relative to the column norm
};

// Throws std::invalid_argument if the operating point is not finite or outside the envelope.
LinearModel linearize(const Model& model, const Data& data, const State& x0, const Commands& u0);

enum class ModeKind { short_period, phugoid, dutch_roll, roll, spiral, other };
const char* mode_name(ModeKind k);

struct Mode {
  ModeKind kind = ModeKind::other;
  std::complex<double> eigenvalue;
  double wn_radps = 0;          // |lambda|
  double zeta = 0;              // -Re/|lambda| (1 for a stable real root)
  double time_constant_s = 0;   // -1/Re for a real root (negative: divergent), 0 otherwise
  double lateral_fraction = 0;  // share of the eigenvector in v, p, r, phi
};

// Modes of the bare airframe: eigenvalues of the [u v w p q r phi theta] block (servos, heading,
// position and the weak altitude coupling left out, as in CR-2144), named by their eigenvectors.
std::vector<Mode> rigid_body_modes(const LinearModel& lin);

}  // namespace b747::aircraft
