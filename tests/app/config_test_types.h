// Parameter structs shaped like the simulator's, for the configuration reader's tests.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "app/config_include.h"

namespace b747::app::test {

enum class Severity { light, moderate, severe };

struct Fault {
  std::string surface;
  double onset_s = 0;
  double value = 0;  // default: no deflection offset
  template <class V> void visit(V& v) {
    v.field("surface", surface);
    v.field("onset_s", onset_s, 0.0, 1000.0);
    v.optional("value", value, -1.0, 1.0);
  }
  bool operator==(const Fault&) const = default;
};

struct EngineParams {
  double max_thrust_N = 0;
  double spool_tau_s = 0;
  std::string model;
  std::string note = "none";
  template <class V> void visit(V& v) {
    v.field("max_thrust_N", max_thrust_N, 1.0e4, 1.0e6);
    v.field("spool_tau_s", spool_tau_s, 0.01, 20.0);
    v.field("model", model);
    v.optional("note", note);
  }
  bool operator==(const EngineParams&) const = default;
};

struct Window {
  double min_s = 0;
  double max_s = 0;
  template <class V> void visit(V& v) {
    v.field("min_s", min_s);
    v.field("max_s", max_s);
  }
  template <class C> void check(C& c) const {
    if (!(min_s < max_s)) c.fail("max_s", "must be greater than min_s");
  }
  bool operator==(const Window&) const = default;
};

struct Scenario {
  std::string name;
  double duration_s = 0;
  int seed = 0;
  bool gusts = false;
  Severity severity = Severity::light;
  std::array<double, 3> wind_n_mps{};
  std::vector<Fault> faults;
  EngineParams engine;
  Window window;
  int steps = 10;  // default when absent
  std::vector<int> channels;
  template <class V> void visit(V& v) {
    v.field("name", name);
    v.field("duration_s", duration_s, 1.0, 3600.0);
    v.field("seed", seed);
    v.field("gusts", gusts);
    v.choice("severity", severity,
             {{"light", Severity::light}, {"moderate", Severity::moderate},
              {"severe", Severity::severe}});
    v.field("wind_n_mps", wind_n_mps);
    v.field("faults", faults);
    v.field("engine", engine);
    v.field("window", window);
    v.optional("steps", steps, 1, 1000);
    v.optional("channels", channels, 0, 29);
  }
  bool operator==(const Scenario&) const = default;
};

inline constexpr const char* kValidScenario = R"(name: rudder runaway
duration_s: 120
seed: 42
gusts: true
severity: moderate
wind_n_mps: [1.5, -2, 0]
faults:
  - surface: rudder
    onset_s: 10.5
  - surface: elevator
    onset_s: 30
    value: -0.25
engine:
  max_thrust_N: 2.5e5
  spool_tau_s: 1.2
  model: jt9d
window:
  min_s: 0
  max_s: 60
)";

/// A scenario that names its aircraft's engine in another file.
struct IncludingScenario {
  std::string name;
  Included<EngineParams> engine;
  std::vector<Included<Fault>> faults;
  template <class V> void visit(V& v) {
    v.field("name", name);
    v.field("engine", engine);
    v.optional("faults", faults);
  }
  bool operator==(const IncludingScenario&) const = default;
};

}  // namespace b747::app::test
