#include "aircraft/servos.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace b747::aircraft {

double float_position(const Servo& s, const ServoAir& air) noexcept {
  switch (s.float_flow) {
    case FloatFlow::alpha: return std::clamp(s.float_gain * air.alpha_rad, s.min, s.max);
    case FloatFlow::beta: return std::clamp(s.float_gain * air.beta_rad, s.min, s.max);
    case FloatFlow::none: break;
  }
  return std::clamp(0.0, s.min, s.max);
}

Range reachable_range(const Servo& s, const ServoAir& air) noexcept {
  Range r{s.min, s.max};
  if (s.blowdown_onset_qbar_Pa <= 0.0 || air.qbar_Pa <= s.blowdown_onset_qbar_Pa) return r;
  // Hinge moment linear in (delta - float): the actuator's maximum moment holds a deflection
  // from the float position that falls as 1/qbar; at the onset it equals the larger stop.
  const double half_width = std::max(std::fabs(s.min), std::fabs(s.max)) * s.blowdown_onset_qbar_Pa / air.qbar_Pa;
  const double centre = float_position(s, air);
  r.lo = std::max(s.min, std::min(centre - half_width, s.max));
  r.hi = std::min(s.max, std::max(centre + half_width, s.min));
  return r;
}

double outboard_aileron_gain(const Model& m, const double* x) noexcept {
  return std::clamp(x[servo_state(Control::outer_flaps)] / m.aileron_lockout_full_flap_rad, 0.0, 1.0);
}

namespace {

struct ServoDrive {
  double target = 0, rate_up = 0, rate_down = 0;
  bool locked = false;
};

ServoDrive drive(const Model& m, const Data& d, Control c, double t_s, const double* x,
                 double command, const ServoAir& air) {
  const Servo& s = m.servos[c];
  const ActiveFault& f = d.faults[c];
  ServoDrive out{command, s.rate_up, s.rate_down, false};
  bool hinge_limited = is_surface(c);
  if (c == Control::left_outer_aileron || c == Control::right_outer_aileron)
    out.target *= outboard_aileron_gain(m, x);
  if (f.active) {
    switch (f.kind) {
      case FaultKind::lock_in_place:
        out.locked = true;
        out.target = f.position;
        return out;
      case FaultKind::runaway:
        out.target = f.target;
        out.rate_up = out.rate_down = f.rate;
        break;
      case FaultKind::float_surface:
        // No actuator force: the surface settles on its zero-hinge-moment position.
        out.target = float_position(s, air);
        out.rate_up = out.rate_down = std::numeric_limits<double>::infinity();
        hinge_limited = false;
        break;
      case FaultKind::oscillatory:
        out.target += f.amplitude * std::sin(f.omega_radps * (t_s - f.t0_s));
        break;
      case FaultKind::engine_failure:
      case FaultKind::engine_separation:
        out.target = s.min;
        break;
      case FaultKind::loss_of_effectiveness: break;
    }
  }
  out.target = std::clamp(out.target, s.min, s.max);
  if (hinge_limited) {
    const Range r = reachable_range(s, air);
    out.target = std::clamp(out.target, r.lo, r.hi);
  }
  return out;
}

}  // namespace

double servo_target(const Model& m, const Data& d, Control c, double t_s, const double* x,
                    double command, const ServoAir& air) noexcept {
  return drive(m, d, c, t_s, x, command, air).target;
}

double servo_rate(const Model& m, const Data& d, Control c, double t_s, const double* x,
                  double command, const ServoAir& air) noexcept {
  const ServoDrive dr = drive(m, d, c, t_s, x, command, air);
  if (dr.locked) return 0.0;
  const double position = x[servo_state(c)];
  return std::clamp((dr.target - position) / m.servos[c].time_constant_s, -dr.rate_down, dr.rate_up);
}

}  // namespace b747::aircraft
