// The plant's mutable data and its right-hand side (MuJoCo's mjData / mj_forward). The app owns a
// Model (const) and a Data, and integrates derivatives() with CVODE; commands are held over
// each 0.01 s tick, the gust is ramped linearly between tick samples (app/gust_ramp.h).
#pragma once

#include <array>

#include "aircraft/controls.h"
#include "aircraft/faults.h"
#include "aircraft/gust.h"
#include "aircraft/mass_properties.h"
#include "aircraft/model.h"
#include "aircraft/outputs.h"
#include "aircraft/state.h"

namespace b747::aircraft {

// What changes during a run besides the integrated state: the rigid body (engine separation),
// active faults, and which engines are gone.
struct Data {
  MassProperties mass;
  PerControl<ActiveFault> faults;
  PerControl<double> effectiveness;  // 1 = healthy
  std::array<bool, kNumEngines> engine_separated{};
};

Data make_data(const Model& model);

// Commands in SI: rad for surfaces, EPR for engines, 0 (up) .. 1 (down) for the gear.
using Commands = PerControl<double>;

enum class Status { ok, non_finite_input, out_of_envelope };
const char* describe(Status s) noexcept;

// x' = f(t, x, u, gust). x and xdot hold kNumStates values. Never throws and never allocates.
// non_finite_input: xdot is zeroed. out_of_envelope (alpha, beta, V or h outside the model's
// validity): xdot is still computed, so a caller may choose to continue.
Status derivatives(const Model& model, const Data& data, double t_s, const double* x,
                   const Commands& u, const Gust& gust, double* xdot) noexcept;

// Everything the log needs from a state.
struct FlightState {
  double h_m = 0, V_tas_mps = 0, alpha_rad = 0, beta_rad = 0, mach = 0, qbar_Pa = 0;
  double phi_rad = 0, theta_rad = 0, psi_rad = 0;  // psi in (-pi, pi] from the quaternion
  double p_radps = 0, q_radps = 0, r_radps = 0;
  double x_north_m = 0, y_east_m = 0;
  PerControl<double> positions;  // actual servo positions, SI
  std::array<double, kNumEngines> epr{};
  std::array<double, kNumEngines> thrust_N{};
};

FlightState observe(const Model& model, const Data& data, const double* x,
                    const Gust& gust = {}) noexcept;

// The paper's Table 2 outputs without noise. psi is wrapped; the sensor model unwraps it.
Outputs true_outputs(const FlightState& s) noexcept;

// Activates a fault on the named controls at time t_s. Throws std::invalid_argument for an
// unknown name or a kind that does not apply to a control (at scenario time, not in the loop).
// May change the servo state in x (lock at a given position) and the mass properties (engine
// separation): re-initialise the integrator afterwards.
void activate_fault(const Model& model, Data& data, const FaultSpec& spec, double t_s, double* x);

}  // namespace b747::aircraft
