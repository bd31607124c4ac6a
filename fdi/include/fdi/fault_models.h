// Builds the bank from a nominal model and a list of anticipated input faults: a surface (or a
// group of surfaces moving together) that no longer follows its command but holds an unknown
// position (lock) or moves at an unknown rate (runaway). The unknown position, and rate, become
// augmented states that act through the surface's B columns in place of the command.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "fdi/linear_model.h"

namespace b747::fdi {

enum class StuckDynamics {
  lock,     // holds an unknown position: a random walk of small intensity
  runaway,  // moves at an unknown, nearly constant rate towards a stop: position and rate states
};

struct InputFault {
  std::string label;
  // Over the model's inputs: the affected surfaces' deviations are direction * θ with θ the
  // stuck state; every input with a non-zero entry loses its command. E.g. all four elevators
  // with direction 1 each, or the ailerons antisymmetrically with ±1.
  Eigen::VectorXd direction;
  StuckDynamics dynamics = StuckDynamics::lock;
};

// Noise of the augmented states, in the units of the model's inputs (rad for surfaces).
struct FaultModelParams {
  // How far a healthy surface may be from its command (actuator lag, rate limit): the prior
  // spread of the stuck position when a model takes over.
  double surface_tracking_std = 0;
  // Drift allowed to a locked position.
  double lock_walk_std_per_sqrt_s = 0;
  // Prior spread of a runaway rate, and its drift (a runaway stops at its stop).
  double runaway_rate_std_per_s = 0;
  double runaway_rate_walk_std_per_s_sqrt_s = 0;

  template <class V>
  void visit(V& v) {
    v.field("surface_tracking_std", surface_tracking_std, 1e-9, 1.0);
    v.field("lock_walk_std_per_sqrt_s", lock_walk_std_per_sqrt_s, 1e-12, 1.0);
    v.field("runaway_rate_std_per_s", runaway_rate_std_per_s, 1e-9, 10.0);
    v.field("runaway_rate_walk_std_per_s_sqrt_s", runaway_rate_walk_std_per_s_sqrt_s, 1e-12, 10.0);
  }
};

// The nominal model's parts, in deviations from the operating point, sampled every dt_s.
struct NominalModel {
  Eigen::MatrixXd A, B, C, Q;  // n x n, n x m, p x n, n x n
  Eigen::MatrixXd R;           // p x p sensor noise
  Eigen::VectorXd u_op, y_op;  // m, p
  Eigen::MatrixXd P0;          // n x n initial covariance (x0 = 0: start at the operating point)
};

// Model 0 is the nominal, model k the fault faults[k−1]. Every fault's states are augmented
// into every model: where that fault is absent the stuck position follows the command (so the
// IMM hands a fault model the surface's last position as its prior) and the rate is zero.
// Each fault model carries its estimates as parameters "<label>.position" (and ".rate"), in the
// units of the first affected input, offset by its operating point.
ModelSet build_fault_model_set(const NominalModel& nominal, const std::vector<InputFault>& faults,
                               const FaultModelParams& params, double dt_s);

}  // namespace b747::fdi
