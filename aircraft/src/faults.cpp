#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "aircraft/plant.h"

namespace b747::aircraft {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

[[noreturn]] void fail(const std::string& control, const std::string& why) {
  throw std::invalid_argument("fault on '" + control + "': " + why);
}

}  // namespace

void activate_fault(const Model& m, Data& d, const FaultSpec& spec, double t_s, double* x) {
  if (spec.controls.empty()) throw std::invalid_argument("fault names no control");
  // Validate every name before changing anything, so a bad spec leaves the plant untouched.
  std::vector<Control> targets;
  for (const std::string& n : spec.controls) {
    const std::optional<Control> c = control_from_name(n);
    if (!c) fail(n, "not a Table A1 control name");
    const bool engine = is_engine(*c), surface = is_surface(*c);
    switch (spec.kind) {
      case FaultKind::runaway:
      case FaultKind::float_surface:
      case FaultKind::oscillatory:
        if (!surface) fail(n, "this fault kind applies to control surfaces only");
        break;
      case FaultKind::lock_in_place:
        if (!surface && !std::isnan(spec.position_deg)) fail(n, "position_deg applies to surfaces only");
        break;
      case FaultKind::loss_of_effectiveness:
        if (!surface && !engine) fail(n, "the gear has no effectiveness to lose");
        break;
      case FaultKind::engine_failure:
      case FaultKind::engine_separation:
        if (!engine) fail(n, "engine faults apply to engine_1..engine_4 only");
        if (d.engine_separated[engine_index(*c)]) fail(n, "this engine has already separated");
        break;
    }
    targets.push_back(*c);
  }

  for (Control c : targets) {
    ActiveFault f;
    f.active = true;
    f.kind = spec.kind;
    f.t0_s = t_s;
    const Servo& s = m.servos[c];
    switch (spec.kind) {
      case FaultKind::lock_in_place:
        if (!std::isnan(spec.position_deg))
          x[servo_state(c)] = std::clamp(spec.position_deg * kDeg, s.min, s.max);
        f.position = x[servo_state(c)];
        break;
      case FaultKind::runaway:
        f.target = std::clamp(spec.target_deg * kDeg, s.min, s.max);
        f.rate = spec.rate_deg_s * kDeg;
        break;
      case FaultKind::oscillatory:
        f.amplitude = spec.amplitude_deg * kDeg;
        f.omega_radps = 2.0 * std::numbers::pi * spec.frequency_hz;
        break;
      case FaultKind::loss_of_effectiveness:
        d.effectiveness[c] = spec.effectiveness;
        break;
      case FaultKind::engine_separation: {
        const std::size_t i = engine_index(c);
        d.mass = remove_point_mass(d.mass, m.engines[i].mass_kg, m.engines[i].position_b_m);
        d.engine_separated[i] = true;
        break;
      }
      case FaultKind::float_surface:
      case FaultKind::engine_failure: break;
    }
    d.faults[c] = f;
  }
}

}  // namespace b747::aircraft
