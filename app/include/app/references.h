// The reference trajectory of a scenario: the controlled variables h, ψ and V_TAS of the
// paper's outer loop, changed by timed events (the paper: ψ 180 → 300 deg at T = 100 s,
// h 980 → 100 m at T = 200 s). Between events a reference holds its value.
#pragma once

#include <optional>
#include <vector>

namespace b747::app {

struct ReferenceEvent {
  double t_s = 0.0;
  std::optional<double> h_m;
  std::optional<double> psi_deg;
  std::optional<double> V_tas_mps;

  template <class V> void visit(V& v) {
    v.field("t_s", t_s, 0.0, 1.0e6);
    v.optional("h_m", h_m, -400.0, 13000.0);
    v.optional("psi_deg", psi_deg, -720.0, 720.0);
    v.optional("V_tas_mps", V_tas_mps, 50.0, 300.0);
  }
  template <class C> void check(C& c) const {
    if (!h_m && !psi_deg && !V_tas_mps) c.fail("t_s", "a reference event must set h_m, psi_deg or V_tas_mps");
  }
};

struct Setpoints {
  double h_m = 0.0;
  double psi_rad = 0.0;  // unwrapped: continuous with the previous reference
  double V_tas_mps = 0.0;
};

class ReferenceSchedule {
 public:
  // Events are applied in time order (stable for equal times). A new heading is unwrapped to
  // the angle nearest the previous heading reference, so 180 → 300 deg is a 120 deg right turn
  // and 350 → 10 deg a 20 deg right turn, never a turn the long way round.
  ReferenceSchedule(Setpoints initial, std::vector<ReferenceEvent> events);

  // The references in force at t_s (an event at t_s is in force at t_s).
  Setpoints at(double t_s) const;

 private:
  struct Step {
    double t_s;
    Setpoints value;
  };
  std::vector<Step> steps_;  // steps_[0] is the initial condition at t = -inf
};

}  // namespace b747::app
