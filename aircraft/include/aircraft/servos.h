// The 30 servos: first-order lag with a rate limit (a clamp on the derivative, so CVODE sees a
// continuous state), mechanical stops, the hinge-moment (blowdown) limit that shrinks with
// dynamic pressure, the outboard-aileron lockout, and the fault overrides.
#pragma once

#include "aircraft/controls.h"
#include "aircraft/model.h"
#include "aircraft/plant.h"

namespace b747::aircraft {

struct ServoAir {
  double qbar_Pa = 0, alpha_rad = 0, beta_rad = 0;
};

struct Range {
  double lo = 0, hi = 0;
};

// Zero-hinge-moment position of a surface in this flow.
double float_position(const Servo& s, const ServoAir& air) noexcept;

// Positions the actuator can hold against the air: the stops, narrowed around the float position
// once the hinge moment at the stop exceeds the actuator's (above blowdown_onset_qbar_Pa).
Range reachable_range(const Servo& s, const ServoAir& air) noexcept;

// Fraction of the outboard ailerons' command that passes the flap-driven lockout.
double outboard_aileron_gain(const Model& m, const double* x) noexcept;

// Where a servo settles for a held command: the command after lockout, fault override, stops
// and blowdown (not a locked or floating surface's own position: see servo_rate).
double servo_target(const Model& m, const Data& d, Control c, double t_s, const double* x,
                    double command, const ServoAir& air) noexcept;

// d(position)/dt of one servo.
double servo_rate(const Model& m, const Data& d, Control c, double t_s, const double* x,
                  double command, const ServoAir& air) noexcept;

}  // namespace b747::aircraft
