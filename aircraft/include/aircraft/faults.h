// Actuator, surface and engine faults. A scenario describes one with a FaultSpec (read from YAML
// through visit); the app activates it at a tick with activate_fault(), which changes Data and,
// for a lock at a given position, the servo state (re-initialise the integrator afterwards).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "aircraft/controls.h"

namespace b747::aircraft {

enum class FaultKind {
  lock_in_place,          // surface or engine frozen, at its current or a given position
  runaway,                // surface driven to target_deg at rate_deg_s (hard-over), then held
  float_surface,          // surface follows its zero-hinge-moment position
  loss_of_effectiveness,  // surface force/moment or engine thrust scaled by effectiveness
  oscillatory,            // amplitude_deg sine at frequency_hz added to the servo command
  engine_failure,         // thrust to zero; the engine winds down to idle EPR
  engine_separation,      // engine failure + its mass and the wing lift/drag on that side
};

struct FaultSpec {
  FaultKind kind = FaultKind::lock_in_place;
  std::vector<std::string> controls;  // Table A1 names, e.g. upper_rudder, engine_3
  double position_deg = std::numeric_limits<double>::quiet_NaN();  // lock: absent = current
  double target_deg = 0.0;      // runaway
  double rate_deg_s = 0.0;      // runaway
  double effectiveness = 1.0;   // loss_of_effectiveness: remaining fraction
  double amplitude_deg = 0.0;   // oscillatory
  double frequency_hz = 0.0;    // oscillatory

  template <class V> void visit(V& v) {
    v.choice("kind", kind,
             {{"lock_in_place", FaultKind::lock_in_place},
              {"runaway", FaultKind::runaway},
              {"float", FaultKind::float_surface},
              {"loss_of_effectiveness", FaultKind::loss_of_effectiveness},
              {"oscillatory", FaultKind::oscillatory},
              {"engine_failure", FaultKind::engine_failure},
              {"engine_separation", FaultKind::engine_separation}});
    v.field("controls", controls);
    v.optional("position_deg", position_deg, -90.0, 90.0);
    v.optional("target_deg", target_deg, -90.0, 90.0);
    v.optional("rate_deg_s", rate_deg_s, 0.0, 1000.0);
    v.optional("effectiveness", effectiveness, 0.0, 1.0);
    v.optional("amplitude_deg", amplitude_deg, 0.0, 90.0);
    v.optional("frequency_hz", frequency_hz, 0.0, 100.0);
  }
  template <class C> void check(C& c) const {
    if (controls.empty()) c.fail("controls", "names at least one Table A1 control");
    if (kind == FaultKind::runaway && !(rate_deg_s > 0.0)) c.fail("rate_deg_s", "runaway needs a rate > 0");
    if (kind == FaultKind::oscillatory && !(frequency_hz > 0.0))
      c.fail("frequency_hz", "oscillatory needs a frequency > 0");
  }
};

// A fault as it acts on one control inside the derivatives (SI).
struct ActiveFault {
  bool active = false;
  FaultKind kind = FaultKind::lock_in_place;
  double position = 0;   // lock: the frozen position
  double target = 0;     // runaway target
  double rate = 0;       // runaway rate, per second
  double amplitude = 0;  // oscillatory
  double omega_radps = 0;
  double t0_s = 0;
};

}  // namespace b747::aircraft
