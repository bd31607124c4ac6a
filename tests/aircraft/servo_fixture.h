// A hand-built Model with round servo numbers, for the servo and fault mechanics tests (the
// configured 747 is tested in tests/app/aircraft_config_test.cpp).
#pragma once

#include <numbers>

#include "aircraft/model.h"

namespace b747::aircraft::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline Model servo_model() {
  Model m;
  for (Control c : all_controls()) {
    Servo& s = m.servos[c];
    s.min = -20 * kDeg;
    s.max = 20 * kDeg;
    s.rate_up = s.rate_down = 40 * kDeg;
    s.time_constant_s = 0.05;
  }
  Servo& rudder = m.servos[Control::upper_rudder];
  rudder.min = -25 * kDeg;
  rudder.max = 25 * kDeg;
  rudder.rate_up = rudder.rate_down = 50 * kDeg;
  rudder.blowdown_onset_qbar_Pa = 5000;
  rudder.float_flow = FloatFlow::beta;
  rudder.float_gain = 0.5;
  Servo& aileron = m.servos[Control::right_inner_aileron];
  aileron.float_flow = FloatFlow::alpha;
  aileron.float_gain = -0.5;
  Servo& stab = m.servos[Control::stabilizer];
  stab.min = -11 * kDeg;
  stab.max = 4 * kDeg;
  stab.rate_up = stab.rate_down = 0.5 * kDeg;
  stab.time_constant_s = 0.1;
  for (Control e : {Control::engine_1, Control::engine_2, Control::engine_3, Control::engine_4}) {
    Servo& s = m.servos[e];
    s.min = 1.0;
    s.max = 1.5;
    s.rate_up = 0.1;
    s.rate_down = 0.25;
    s.time_constant_s = 1.0;
  }
  m.servos[Control::landing_gear] = Servo{0.0, 1.0, 0.1, 0.1, 0.5, 0.0, FloatFlow::none, 0.0};
  m.aileron_lockout_full_flap_rad = 5 * kDeg;
  m.nominal_mass.mass_kg = 1e5;
  for (std::size_t i = 0; i < kNumEngines; ++i) {
    m.engines[i].mass_kg = 4000;
    m.engines[i].position_b_m = Eigen::Vector3d(5.0, i < 2 ? -15.0 : 15.0, 2.0);
  }
  return m;
}

}  // namespace b747::aircraft::test
