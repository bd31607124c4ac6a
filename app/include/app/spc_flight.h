// The fault-tolerant controller of the paper's Fig. 1: the outer loop (eqs. 1-2) feeding a
// subspace predictive controller per fault mode (Table 1 input sets), each initialised from
// open-loop identification data of the matching model (Sec. IV).
#pragma once

#include <memory>
#include <vector>

#include "app/allocation.h"
#include "app/flight.h"
#include "app/identification.h"
#include "app/run_log.h"
#include "control/outer_loop.h"
#include "control/spc.h"

namespace b747::app {

// One SPC mode: its settings, the excitation of its identification flight, and the scales of
// the deviations it works in (one per input, one per Table 2 output, physical units: rad, m/s, m).
struct SpcModeParams {
  control::SpcParams spc;
  std::vector<double> excitation_amplitude;  // one per input of the set
  std::vector<double> output_scale;          // 7: phi, theta, psi, V, alpha, beta, h
  std::vector<double> output_min, output_max;  // soft bounds, 7 each; empty = none

  template <class V> void visit(V& v) {
    v.field("spc", spc);
    v.field("excitation_amplitude", excitation_amplitude);
    v.field("output_scale", output_scale);
    v.optional("output_min", output_min);
    v.optional("output_max", output_max);
  }
};

struct SpcFlightParams {
  control::OuterLoopParams outer;
  ExcitationParams excitation;
  double identification_s = 0.0;  // j / 10 Hz: the paper's 100 s
  SpcModeParams nominal;

  template <class V> void visit(V& v) {
    v.field("outer", outer);
    v.field("excitation", excitation);
    v.field("identification_s", identification_s, 1.0, 1000.0);
    v.field("nominal", nominal);
  }
};

class SpcFlight : public FlightController {
 public:
  // Flies the identification flight(s) at construction. `log` may be null.
  SpcFlight(const SpcFlightParams& params, const FlightSetup& setup, const aircraft::TrimResult& trim,
            RunLog* log);
  ~SpcFlight() override;

  void step(double t_s, const aircraft::Outputs& measured, const Setpoints& references,
            aircraft::Commands& commands) override;

 private:
  struct Mode;
  struct Channels;
  SpcFlightParams params_;
  control::OuterLoop outer_;
  std::unique_ptr<Mode> active_;
  std::unique_ptr<Channels> channels_;
  Eigen::VectorXd y_, r_;
};

}  // namespace b747::app
