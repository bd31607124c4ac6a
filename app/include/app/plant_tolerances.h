// How CVODE's absolute tolerance is spread over the kinds of plant state, so that a metre of
// position, a m/s of velocity and a rad/s of body rate are not held to the same number: the
// tolerance of a state is integrator.absolute_tol times the scale of its kind (in the state's
// unit). One knob (absolute_tol) then tightens or loosens every state together, as the
// reference runs of docs/closed-loop.md ("Performance") do; the scales and the error they give
// are justified there. Scenarios give the table as `integrator.absolute_tol_scale`.
#pragma once

#include <vector>

namespace b747::app {

struct PlantToleranceScales {
  double position_m = 0;    // NED position of the CG
  double velocity_mps = 0;  // body-axis velocity
  double attitude = 0;      // quaternion components (a small angle is twice its component)
  double rate_radps = 0;    // body rates p, q, r
  double surface_rad = 0;   // servo positions of the surfaces
  double engine_epr = 0;    // engine states (EPR)
  double gear = 0;          // gear position, 0 (up) .. 1 (down)

  template <class V> void visit(V& v) {
    v.field("position_m", position_m, 1e-6, 1e12);
    v.field("velocity_mps", velocity_mps, 1e-6, 1e12);
    v.field("attitude", attitude, 1e-6, 1e12);
    v.field("rate_radps", rate_radps, 1e-6, 1e12);
    v.field("surface_rad", surface_rad, 1e-6, 1e12);
    v.field("engine_epr", engine_epr, 1e-6, 1e12);
    v.field("gear", gear, 1e-6, 1e12);
  }
};

// One absolute tolerance per state of aircraft::State, in its layout (aircraft/state.h):
// absolute_tol times the scale of the state's kind.
std::vector<double> plant_absolute_tolerances(double absolute_tol, const PlantToleranceScales& scales);

}  // namespace b747::app
