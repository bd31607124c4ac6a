// Open-loop identification data for initialising an SPC (paper Sec. IV: "matrix R is
// initialized using input-output data obtained from simulation of the open-loop aircraft"):
// the trimmed aircraft, optionally with a fault, flown open loop for j + p samples at 10 Hz
// with a PRBS on each SPC input of an input set, turbulence and sensor noise as in the run.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "app/allocation.h"
#include "app/flight.h"

namespace b747::app {

// The default for every input; a mode may set its own per input (SpcModeParams).
struct ExcitationParams {
  double switch_probability = 0.0;  // per 0.1 s step: mean PRBS hold 0.1 s / p

  template <class V> void visit(V& v) { v.field("switch_probability", switch_probability, 0.01, 1.0); }
};

struct IdentificationData {
  Eigen::MatrixXd u;  // m × samples, SPC inputs (increments from trim), column k at t = 0.1 k
  Eigen::MatrixXd y;  // l × samples, measured Table 2 outputs at the same instants (before u_k acts)
};

// `setup` is the run's own (aircraft, trim, turbulence, sensors, integrator); its faults and
// references are replaced by `faults` and none. amplitudes and switch_probabilities (per
// 0.1 s step): one per input of `set`.
IdentificationData identification_flight(const FlightSetup& setup, InputSetKind set,
                                         const std::vector<double>& amplitudes,
                                         const std::vector<double>& switch_probabilities, int samples,
                                         const std::vector<TimedFault>& faults, std::uint64_t seed);

}  // namespace b747::app
