// The fault-tolerant controller of the paper's Fig. 1: the outer loop (eqs. 1-2) feeding a
// subspace predictive controller per fault mode (Table 1 input sets), each initialised from
// open-loop identification data of the matching model (Sec. IV).
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "app/allocation.h"
#include "app/fault_monitor.h"
#include "app/flight.h"
#include "app/identification.h"
#include "app/identification_cache.h"
#include "app/run_log.h"
#include "control/outer_loop.h"
#include "control/spc.h"

namespace b747::app {

// One SPC mode: its settings, the excitation of its identification flight, and the scales of
// the deviations it works in (one per input, one per Table 2 output, physical units: rad, m/s, m).
struct SpcModeParams {
  control::SpcParams spc;
  std::vector<double> excitation_amplitude;  // one per input of the set
  // PRBS switch probability per 0.1 s step, one per input; empty = excitation.switch_probability
  std::vector<double> excitation_switch_probability;
  std::vector<double> output_scale;          // 7: phi, theta, psi, V, alpha, beta, h
  std::vector<double> output_min, output_max;  // soft bounds, 7 each; empty = none

  template <class V> void visit(V& v) {
    v.field("spc", spc);
    v.field("excitation_amplitude", excitation_amplitude);
    v.optional("excitation_switch_probability", excitation_switch_probability, 0.01, 1.0);
    v.field("output_scale", output_scale);
    v.optional("output_min", output_min);
    v.optional("output_max", output_max);
  }

  template <class C> void check(C& c) const {
    if (!excitation_switch_probability.empty() && excitation_switch_probability.size() != excitation_amplitude.size())
      c.fail("excitation_switch_probability", "needs one value per excitation_amplitude");
  }
};

// What changes on a declaration besides the input set (paper Sec. V.B: after the elevator
// lock the airspeed reference is raised so the stabilizer has authority).
struct ReconfigurationParams {
  double elevator_lock_airspeed_increase_mps = 0.0;
  double airspeed_reference_rate_mps2 = 0.0;  // the raise is a ramp, not a step

  template <class V> void visit(V& v) {
    v.field("elevator_lock_airspeed_increase_mps", elevator_lock_airspeed_increase_mps, 0.0, 40.0);
    v.field("airspeed_reference_rate_mps2", airspeed_reference_rate_mps2, 0.01, 5.0);
  }
};

struct SpcFlightParams {
  control::OuterLoopParams outer;
  ExcitationParams excitation;
  double identification_s = 0.0;  // j / 10 Hz: the paper's 100 s
  // The identification flights are part of the controller's design, not of the run: they draw
  // their turbulence, noise and PRBS from this seed, so every run of a campaign starts from
  // the same data (and the cache can serve it).
  int identification_seed = 0;
  SpcModeParams nominal;          // Table 1 column by column
  SpcModeParams elevator_lock;
  SpcModeParams unanticipated;    // also flies anticipated faults without a set of their own
  ReconfigurationParams reconfiguration;

  template <class V> void visit(V& v) {
    v.field("outer", outer);
    v.field("excitation", excitation);
    v.field("identification_s", identification_s, 1.0, 1000.0);
    v.field("identification_seed", identification_seed, 0, 2147483647);
    v.field("nominal", nominal);
    v.field("elevator_lock", elevator_lock);
    v.field("unanticipated", unanticipated);
    v.field("reconfiguration", reconfiguration);
  }

  // What the reader cannot see per key: list lengths that depend on the mode's input set, and
  // enough identification samples for each mode's batch factor.
  template <class C> void check(C& c) const {
    check_mode(c, "nominal", nominal, input_set_size(InputSetKind::nominal));
    check_mode(c, "elevator_lock", elevator_lock, input_set_size(InputSetKind::elevator_lock));
    check_mode(c, "unanticipated", unanticipated, input_set_size(InputSetKind::unanticipated));
  }

 private:
  template <class C> void check_mode(C& c, const std::string& name, const SpcModeParams& p, int m) const {
    const int l = static_cast<int>(aircraft::kNumOutputs);
    const auto sized = [&](const std::vector<double>& v, int n, const char* key, const char* per) {
      if (static_cast<int>(v.size()) != n)
        c.fail(name + "." + key, "needs " + std::to_string(n) + " values, one per " + per + ", got " +
                                     std::to_string(v.size()));
    };
    sized(p.excitation_amplitude, m, "excitation_amplitude", "input of the set");
    sized(p.output_scale, l, "output_scale", "Table 2 output");
    if (!p.output_min.empty() || !p.output_max.empty()) {
      sized(p.output_min, l, "output_min", "Table 2 output");
      sized(p.output_max, l, "output_max", "Table 2 output");
      for (std::size_t i = 0; i < p.output_min.size() && i < p.output_max.size(); ++i)
        if (!(p.output_min[i] <= p.output_max[i])) {
          c.fail(name + ".output_max", "must not be below output_min (entry " + std::to_string(i) + ")");
          break;
        }
    }
    sized(p.spc.output_weight, l, "spc.output_weight", "Table 2 output");
    sized(p.spc.input_weight, m, "spc.input_weight", "input of the set");
    sized(p.spc.input_rate_weight, m, "spc.input_rate_weight", "input of the set");
    // the batch factor of eq. 11 needs at least as many columns j as its rows p(m + l) + l
    const long j = std::lround(identification_s / (kTick_s * kTicksPerControlStep));
    const int rows = p.spc.past_horizon * (m + l) + (p.spc.estimate_offset ? 1 : 0) + l;
    if (j < rows)
      c.fail("identification_s", "gives " + std::to_string(j) + " samples; the " + name + " mode's past horizon of " +
                                     std::to_string(p.spc.past_horizon) + " needs at least " + std::to_string(rows) +
                                     " (p(m + l) + l)");
  }
};

// The input set that flies a classified mode: the elevator lock has its own (Table 1), every
// other declaration (unanticipated, or an anticipated fault without a set of its own) the
// unanticipated one.
InputSetKind input_set_for(fdi::FaultMode mode, const std::string& fault_label);

// Where the identification data come from: flown, or read from the cache. `context` is the
// text of the run's configuration that determines the flight (aircraft, initial condition,
// turbulence, wind, sensors, integrator, build); the mode adds its own part.
struct IdentificationSource {
  const IdentificationCache* cache = nullptr;
  std::string context;
};

class SpcFlight : public FlightController {
 public:
  // Flies the nominal mode's identification flight at construction; a reconfiguration flies
  // that of its mode when it happens. `monitor` (may be null: no reconfiguration) must have
  // stepped before each step() of this controller; `log` may be null.
  SpcFlight(const SpcFlightParams& params, const FlightSetup& setup, const aircraft::TrimResult& trim,
            const FaultMonitor* monitor, RunLog* log, IdentificationSource identification = {});
  ~SpcFlight() override;

  void step(double t_s, const aircraft::Outputs& measured, const Setpoints& references,
            aircraft::Commands& commands) override;

 private:
  struct Mode;
  struct Channels;
  struct History;
  void reconfigure(double t_s, InputSetKind kind);
  SpcFlightParams params_;
  FlightSetup setup_;
  aircraft::TrimResult trim_;
  aircraft::Outputs y_trim_;
  const FaultMonitor* monitor_;
  RunLog* log_;
  IdentificationSource identification_;
  control::OuterLoop outer_;
  std::unique_ptr<Mode> active_;
  std::unique_ptr<History> history_;
  std::unique_ptr<Channels> channels_;
  fdi::FaultMode handled_{};
  double airspeed_offset_mps_ = 0.0, airspeed_offset_target_mps_ = 0.0;
  Eigen::VectorXd y_, r_;
};

}  // namespace b747::app
