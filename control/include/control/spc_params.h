// Run-time configuration of the subspace predictive controller (paper Sec. III). All sizes and
// guards are read here; nothing about the controller is a compile-time constant. Weights are per
// physical unit (e.g. 1/deg² for an output in degrees) and are converted to the scaled
// deviations the controller works in. See docs/spc.md for every field's role and derivation.
#pragma once

#include <vector>

namespace b747::control {

struct SpcParams {
  // Predictor (eqs. 9-17).
  int past_horizon = 0;          // p: past samples in the VARX regressor
  int prediction_horizon = 0;    // N_p (= f here: the predictor is built to N_p steps)
  int control_horizon = 0;       // N_c: free moves, input held afterwards (matrix E, eq. 21)
  double forgetting = 0.0;       // λ of eq. 17
  bool estimate_offset = false;  // append a constant regressor (affine VARX); default off

  // Guards (see spc-prototype-findings.md §5). Each is switchable.
  bool growth_guard = true;         // reject Ξ₀ whose Markov parameters grow over the horizon
  double growth_ratio_max = 10.0;   // max‖h_d‖ (d > N_p/2) / max‖h_d‖ (d ≤ N_p/2)
  double prior_floor = 0.0;         // δ_p: keeps ≈ δ_p·R₀R₀ᵀ of the initial factor; 0 = off
  double ridge = 0.0;               // δ_r: keeps ≈ δ_r·I on R11R11ᵀ (scaled); 0 = off

  // Cost of eq. 20, per output / per input, in physical units.
  std::vector<double> output_weight;      // Q_c diagonal (l)
  std::vector<double> input_weight;       // R_c diagonal (m), on u − u0
  std::vector<double> input_rate_weight;  // R_c^Δ diagonal (m)

  // Soft output constraints (exact penalty): cost ρ₁ ε + ½ ρ₂ ε² on one slack ε ≥ 0 in scaled
  // output units. ρ₁ must exceed the sum of the output-constraint multipliers.
  double slack_linear_weight = 1.0e4;
  double slack_quadratic_weight = 1.0;
  bool slack_per_output = false;  // one ε per bounded output instead of one for all

  // Learning gate: no update while any of the last learning_gate_hold a-priori normalised
  // innovations exceeded learning_gate_innovation (a plant that has just changed must not pull
  // the model before it is classified; the gate re-opens once the data fit again). 0 = off.
  double learning_gate_innovation = 0.0;
  int learning_gate_hold = 1;
  // Samples after a reset from flown data (a reconfiguration) before the predictor learns: the
  // dead-input test first sees the new mode's data against the model it was initialised with.
  int learning_delay = 0;

  // Dead-input test (control/dead_input_test.h), armed by a reset from flown data (a mode
  // entered on a fault declaration): over the last dead_input_window samples, an
  // input whose "sits at a constant" hypothesis gains at least dead_input_evidence (ΔJ, whitened
  // squared innovations) is held at that constant for good: its moves are removed from the QP
  // and its past values in the regressor set to it. 0 = off.
  int dead_input_window = 0;
  double dead_input_evidence = 100.0;
  double dead_input_share = 0.5;  // ... and it must explain this share of the window's J_0
  int dead_input_max = 1;         // inputs that may be declared dead (1: a single fault)

  // Health: memory (samples) of the exponentially weighted "input on its limit" fraction.
  double limit_usage_memory = 600.0;

  template <class V>
  void visit(V& v) {
    v.field("past_horizon", past_horizon, 1, 200);
    v.field("prediction_horizon", prediction_horizon, 1, 500);
    v.field("control_horizon", control_horizon, 1, 100);
    v.field("forgetting", forgetting, 0.5, 1.0);
    v.optional("estimate_offset", estimate_offset);
    v.optional("growth_guard", growth_guard);
    v.optional("growth_ratio_max", growth_ratio_max, 1.0, 1.0e6);
    v.optional("prior_floor", prior_floor, 0.0, 10.0);
    v.optional("ridge", ridge, 0.0, 1.0);
    v.field("output_weight", output_weight);
    v.field("input_weight", input_weight);
    v.field("input_rate_weight", input_rate_weight);
    v.optional("slack_linear_weight", slack_linear_weight, 0.0, 1.0e12);
    v.optional("slack_quadratic_weight", slack_quadratic_weight, 1.0e-9, 1.0e12);
    v.optional("slack_per_output", slack_per_output);
    v.optional("learning_gate_innovation", learning_gate_innovation, 0.0, 1.0e9);
    v.optional("learning_gate_hold", learning_gate_hold, 1, 100000);
    v.optional("learning_delay", learning_delay, 0, 100000);
    v.optional("dead_input_window", dead_input_window, 0, 1000);
    v.optional("dead_input_evidence", dead_input_evidence, 1.0, 1.0e9);
    v.optional("dead_input_share", dead_input_share, 0.0, 1.0);
    v.optional("dead_input_max", dead_input_max, 1, 100);
    v.optional("limit_usage_memory", limit_usage_memory, 1.0, 1.0e7);
  }

  template <class C>
  void check(C& c) const {
    if (control_horizon > prediction_horizon)
      c.fail("control_horizon", "must not exceed prediction_horizon");
    for (double w : output_weight)
      if (!(w >= 0.0)) c.fail("output_weight", "weights must be >= 0");
    for (double w : input_weight)
      if (!(w >= 0.0)) c.fail("input_weight", "weights must be >= 0");
    for (double w : input_rate_weight)
      if (!(w >= 0.0)) c.fail("input_rate_weight", "weights must be >= 0");
  }
};

// Operating point and scales of the deviations the SPC works in: ũ = (u − u0)/u_scale,
// ỹ = (y − y0)/y_scale. Given by the user (e.g. trim and identification-data std).
struct SpcOperatingPoint {
  std::vector<double> u0, u_scale;  // m each, scales > 0
  std::vector<double> y0, y_scale;  // l each, scales > 0
};

}  // namespace b747::control
