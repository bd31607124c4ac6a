// Each fault kind: how it is activated and how it drives the servo.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "aircraft/plant.h"
#include "aircraft/servos.h"
#include "servo_fixture.h"

namespace b747::aircraft {
namespace {

using test::kDeg;

struct FaultCase : ::testing::Test {
  Model m = test::servo_model();
  Data d = make_data(m);
  State x{};
  void activate(FaultSpec f, double t = 10.0) { activate_fault(m, d, f, t, x.data()); }
  double rate(Control c, double cmd, double t = 10.0, ServoAir air = {}) {
    return servo_rate(m, d, c, t, x.data(), cmd, air);
  }
};

FaultSpec spec(FaultKind k, std::vector<std::string> controls) {
  FaultSpec f;
  f.kind = k;
  f.controls = std::move(controls);
  return f;
}

TEST_F(FaultCase, LockInPlaceAtTheCurrentPositionIgnoresCommands) {
  x[servo_state(Control::left_inner_elevator)] = 3 * kDeg;
  activate(spec(FaultKind::lock_in_place, {"left_inner_elevator"}));
  EXPECT_EQ(rate(Control::left_inner_elevator, -15 * kDeg), 0.0);
  EXPECT_EQ(x[servo_state(Control::left_inner_elevator)], 3 * kDeg);
  EXPECT_NE(rate(Control::right_inner_elevator, -15 * kDeg), 0.0);  // the others still work
}

TEST_F(FaultCase, LockAtAGivenPositionMovesTheStateThere) {
  FaultSpec f = spec(FaultKind::lock_in_place,
                     {"right_inner_elevator", "left_inner_elevator", "right_outer_elevator", "left_outer_elevator"});
  f.position_deg = 2.33;  // the paper's elevator lock (Sec. V.B)
  activate(f);
  for (Control c : {Control::right_inner_elevator, Control::left_outer_elevator}) {
    EXPECT_NEAR(x[servo_state(c)], 2.33 * kDeg, 1e-15);
    EXPECT_EQ(rate(c, 0.0), 0.0);
  }
}

TEST_F(FaultCase, RunawayMovesAtItsRateToTheTargetAndStays) {
  FaultSpec f = spec(FaultKind::runaway, {"upper_rudder"});
  f.target_deg = -25;
  f.rate_deg_s = 50;
  activate(f);
  EXPECT_NEAR(rate(Control::upper_rudder, 10 * kDeg), -50 * kDeg, 1e-12);
  double t = 0;
  for (; t < 1.0; t += 1e-4) x[servo_state(Control::upper_rudder)] += 1e-4 * rate(Control::upper_rudder, 10 * kDeg);
  EXPECT_NEAR(x[servo_state(Control::upper_rudder)], -25 * kDeg, 1e-6);
}

TEST_F(FaultCase, FloatingSurfaceSettlesOnItsZeroHingeMomentPosition) {
  activate(spec(FaultKind::float_surface, {"right_inner_aileron"}));
  const ServoAir air{5000, 8 * kDeg, 0.0};
  EXPECT_NEAR(servo_target(m, d, Control::right_inner_aileron, 10, x.data(), 15 * kDeg, air), -4 * kDeg, 1e-15);
  // No actuator: no rate limit, just the lag of the surface.
  EXPECT_NEAR(rate(Control::right_inner_aileron, 15 * kDeg, 10, air), -4 * kDeg / 0.05, 1e-9);
}

TEST_F(FaultCase, OscillatoryFailureAddsASineToTheCommand) {
  FaultSpec f = spec(FaultKind::oscillatory, {"left_outer_elevator"});
  f.amplitude_deg = 2;
  f.frequency_hz = 0.5;
  activate(f, 10.0);
  EXPECT_NEAR(servo_target(m, d, Control::left_outer_elevator, 10.5, x.data(), 1 * kDeg, {}),
              1 * kDeg + 2 * kDeg * std::sin(2 * std::numbers::pi * 0.5 * 0.5), 1e-15);
  EXPECT_NEAR(servo_target(m, d, Control::left_outer_elevator, 11.0, x.data(), 1 * kDeg, {}), 1 * kDeg, 1e-15);
}

TEST_F(FaultCase, LossOfEffectivenessScalesTheControl) {
  FaultSpec f = spec(FaultKind::loss_of_effectiveness, {"upper_rudder", "engine_2"});
  f.effectiveness = 0.3;
  activate(f);
  EXPECT_EQ(d.effectiveness[Control::upper_rudder], 0.3);
  EXPECT_EQ(d.effectiveness[Control::engine_2], 0.3);
  EXPECT_EQ(d.effectiveness[Control::lower_rudder], 1.0);
  EXPECT_NEAR(rate(Control::upper_rudder, 1 * kDeg), 1 * kDeg / 0.05, 1e-12);  // it still moves
}

TEST_F(FaultCase, EngineFailureWindsTheEngineDownToIdle) {
  x[servo_state(Control::engine_1)] = 1.3;
  activate(spec(FaultKind::engine_failure, {"engine_1"}));
  EXPECT_NEAR(rate(Control::engine_1, 1.5), -0.25, 1e-12);
  EXPECT_FALSE(d.engine_separated[0]);
  EXPECT_EQ(d.mass.mass_kg, 1e5);
}

TEST_F(FaultCase, EngineSeparationRemovesTheEngineMass) {
  activate(spec(FaultKind::engine_separation, {"engine_3", "engine_4"}));
  EXPECT_TRUE(d.engine_separated[2]);
  EXPECT_TRUE(d.engine_separated[3]);
  EXPECT_NEAR(d.mass.mass_kg, 1e5 - 8000, 1e-9);
  EXPECT_NEAR(d.mass.cg_b_m.y(), -8000 * 15.0 / (1e5 - 8000), 1e-12);
}

TEST_F(FaultCase, BadSpecsThrowAndLeaveThePlantUntouched) {
  EXPECT_THROW(activate(spec(FaultKind::lock_in_place, {"rudder"})), std::invalid_argument);
  EXPECT_THROW(activate(spec(FaultKind::engine_failure, {"upper_rudder"})), std::invalid_argument);
  EXPECT_THROW(activate(spec(FaultKind::runaway, {"engine_1"})), std::invalid_argument);
  EXPECT_THROW(activate(spec(FaultKind::float_surface, {"landing_gear"})), std::invalid_argument);
  EXPECT_THROW(activate(spec(FaultKind::lock_in_place, {})), std::invalid_argument);
  // A valid name followed by a bad one: nothing is applied.
  EXPECT_THROW(activate(spec(FaultKind::engine_separation, {"engine_3", "stabilizer"})), std::invalid_argument);
  EXPECT_FALSE(d.engine_separated[2]);
  EXPECT_FALSE(d.faults[Control::engine_3].active);
}

}  // namespace
}  // namespace b747::aircraft
