// A scenario: everything one run needs, read strictly from YAML (docs/scenario-format.md).
// The aircraft is an included file (config/…); the initial condition is a trim; references and
// faults are timed events; turbulence, wind, sensors, integrator and log have their own blocks.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "aircraft/aircraft_params.h"
#include "aircraft/dryden.h"
#include "aircraft/faults.h"
#include "aircraft/sensors.h"
#include "aircraft/trim.h"
#include "aircraft/wind.h"
#include "app/config_include.h"
#include "app/cvode_integrator.h"
#include "app/references.h"
#include "app/spc_flight.h"
#include "control/baseline_autopilot.h"
#include "fdi/fdi_config.h"

namespace b747::app {

// A fault and the time it starts. In YAML the fault's keys sit beside t_s:
//   {t_s: 18, kind: runaway, controls: [upper_rudder, lower_rudder], target_deg: -25, rate_deg_s: 50}
struct FaultEvent {
  double t_s = 0.0;
  aircraft::FaultSpec fault;

  template <class V> void visit(V& v) {
    v.field("t_s", t_s, 0.0, 1.0e6);
    fault.visit(v);
  }
  template <class C> void check(C& c) const { fault.check(c); }
};

// open_loop holds the trim commands (for open-loop checks); spc is the paper's
// fault-tolerant controller; baseline the conventional autopilot the paper compares with.
// Each is configured by its own file; a scenario may name both, so `--set controller.kind=...`
// switches between them.
enum class ControllerKind { open_loop, spc, baseline };

struct ControllerChoice {
  ControllerKind kind = ControllerKind::open_loop;
  std::optional<Included<SpcFlightParams>> spc;
  std::optional<Included<control::BaselineParams>> baseline;

  template <class V> void visit(V& v) {
    v.choice("kind", kind, {{"open_loop", ControllerKind::open_loop}, {"spc", ControllerKind::spc},
                            {"baseline", ControllerKind::baseline}});
    v.optional("spc", spc);
    v.optional("baseline", baseline);
  }
  template <class C> void check(C& c) const {
    if (kind == ControllerKind::spc && !spc) c.fail("spc", "kind spc needs its configuration file (spc: ...)");
    if (kind == ControllerKind::baseline && !baseline)
      c.fail("baseline", "kind baseline needs its configuration file (baseline: ...)");
  }
};

struct LogSettings {
  int deflate_level = 1;  // 0 (none, fastest) .. 9; see docs/log-format.md for the cost

  template <class V> void visit(V& v) { v.optional("deflate_level", deflate_level, 0, 9); }
};

struct Scenario {
  std::string name;
  std::string description;
  double duration_s = 0.0;
  int seed = 0;
  Included<aircraft::AircraftParams> aircraft;
  aircraft::TrimSpec initial;
  ControllerChoice controller;
  std::optional<Included<fdi::FdiConfig>> classifier;  // none: no classifier, no reconfiguration
  std::vector<ReferenceEvent> references;
  std::vector<FaultEvent> faults;
  aircraft::TurbulenceParams turbulence;
  aircraft::WindParams wind;
  aircraft::SensorParams sensors;
  IntegratorSettings integrator;
  LogSettings log;

  template <class V> void visit(V& v) {
    v.field("name", name);
    v.optional("description", description);
    v.field("duration_s", duration_s, 0.01, 1.0e5);
    v.field("seed", seed, 0, 2147483647);
    v.field("aircraft", aircraft);
    v.field("initial", initial);
    v.field("controller", controller);
    v.optional("classifier", classifier);
    v.optional("references", references);
    v.optional("faults", faults);
    v.field("turbulence", turbulence);
    v.field("wind", wind);
    v.field("sensors", sensors);
    v.field("integrator", integrator);
    v.optional("log", log);
  }
  template <class C> void check(C& c) const {
    for (const ReferenceEvent& e : references)
      if (e.t_s > duration_s) c.fail("references", "an event lies after duration_s");
    for (const FaultEvent& f : faults)
      if (f.t_s > duration_s) c.fail("faults", "a fault starts after duration_s");
    if (classifier && std::abs((*classifier)->classifier.sample_time_s - kTick_s * kTicksPerControlStep) > 1e-12)
      c.fail("classifier", "its sample_time_s differs from the 0.1 s control step");
  }
};

}  // namespace b747::app
