// Servo mechanics: lag, rate limit, stops, blowdown, float, lockout.
#include "aircraft/servos.h"

#include <gtest/gtest.h>

#include "servo_fixture.h"

namespace b747::aircraft {
namespace {

using test::kDeg;

struct ServoCase : ::testing::Test {
  Model m = test::servo_model();
  Data d = make_data(m);
  State x{};
  double rate(Control c, double cmd, ServoAir air = {}) { return servo_rate(m, d, c, 0.0, x.data(), cmd, air); }
};

TEST_F(ServoCase, SmallStepIsAFirstOrderLag) {
  x[servo_state(Control::left_inner_elevator)] = 1.0 * kDeg;
  EXPECT_NEAR(rate(Control::left_inner_elevator, 2.0 * kDeg), 1.0 * kDeg / 0.05, 1e-12);
}

TEST_F(ServoCase, LargeStepIsRateLimitedBothWays) {
  EXPECT_NEAR(rate(Control::left_inner_elevator, 15 * kDeg), 40 * kDeg, 1e-12);
  EXPECT_NEAR(rate(Control::left_inner_elevator, -15 * kDeg), -40 * kDeg, 1e-12);
  EXPECT_NEAR(rate(Control::stabilizer, -5 * kDeg), -0.5 * kDeg, 1e-12);  // the paper's 0.5 deg/s
  EXPECT_NEAR(rate(Control::engine_2, 1.5), 0.1, 1e-12);
  x[servo_state(Control::engine_2)] = 1.5;
  EXPECT_NEAR(rate(Control::engine_2, 1.0), -0.25, 1e-12);
}

TEST_F(ServoCase, CommandsBeyondTheStopsSettleAtTheStop) {
  EXPECT_NEAR(servo_target(m, d, Control::stabilizer, 0, x.data(), 10 * kDeg, {}), 4 * kDeg, 1e-15);
  EXPECT_NEAR(servo_target(m, d, Control::stabilizer, 0, x.data(), -30 * kDeg, {}), -11 * kDeg, 1e-15);
  // Integrated, the surface never passes the stop.
  double t = 0;
  for (; t < 2.0; t += 1e-3) x[servo_state(Control::left_inner_elevator)] += 1e-3 * rate(Control::left_inner_elevator, 1.0);
  EXPECT_LE(x[servo_state(Control::left_inner_elevator)], 20 * kDeg + 1e-12);
  EXPECT_NEAR(x[servo_state(Control::left_inner_elevator)], 20 * kDeg, 1e-6);
}

TEST_F(ServoCase, BlowdownLimitFallsAsOneOverQbar) {
  const Servo& s = m.servos[Control::upper_rudder];
  for (double q : {1000.0, 5000.0}) {
    const Range r = reachable_range(s, {q, 0.0, 0.0});
    EXPECT_NEAR(r.lo, -25 * kDeg, 1e-15);
    EXPECT_NEAR(r.hi, 25 * kDeg, 1e-15);
  }
  for (double q : {7500.0, 10000.0, 20000.0}) {
    const Range r = reachable_range(s, {q, 0.0, 0.0});
    EXPECT_NEAR(r.hi, 25 * kDeg * 5000 / q, 1e-15);
    EXPECT_NEAR(r.lo, -25 * kDeg * 5000 / q, 1e-15);
  }
  // With sideslip the window moves with the float position (hinge moment zero there).
  const Range r = reachable_range(s, {10000.0, 0.0, 4 * kDeg});
  EXPECT_NEAR(0.5 * (r.lo + r.hi), 0.5 * 4 * kDeg, 1e-15);
}

TEST_F(ServoCase, SurfaceAtItsStopIsPushedBackAsSpeedGrows) {
  x[servo_state(Control::upper_rudder)] = -25 * kDeg;
  EXPECT_EQ(rate(Control::upper_rudder, -25 * kDeg, {4500, 0, 0}), 0.0);
  const double back = rate(Control::upper_rudder, -25 * kDeg, {10000, 0, 0});
  EXPECT_NEAR(back, 50 * kDeg, 1e-12);  // 12.5 deg to go: rate-limited
  x[servo_state(Control::upper_rudder)] = -12.6 * kDeg;
  EXPECT_NEAR(rate(Control::upper_rudder, -25 * kDeg, {10000, 0, 0}), 0.1 * kDeg / 0.05, 1e-9);
}

TEST_F(ServoCase, FloatPositionFollowsTheFlowAngle) {
  EXPECT_NEAR(float_position(m.servos[Control::right_inner_aileron], {0, 6 * kDeg, 0}), -3 * kDeg, 1e-15);
  EXPECT_NEAR(float_position(m.servos[Control::upper_rudder], {0, 0, -8 * kDeg}), -4 * kDeg, 1e-15);
  EXPECT_EQ(float_position(m.servos[Control::stabilizer], {0, 6 * kDeg, 3 * kDeg}), 0.0);
}

TEST_F(ServoCase, OutboardAileronsFollowTheFlapLockout) {
  x[servo_state(Control::outer_flaps)] = 0.0;
  EXPECT_EQ(servo_target(m, d, Control::left_outer_aileron, 0, x.data(), 10 * kDeg, {}), 0.0);
  x[servo_state(Control::outer_flaps)] = 2.5 * kDeg;
  EXPECT_NEAR(servo_target(m, d, Control::left_outer_aileron, 0, x.data(), 10 * kDeg, {}), 5 * kDeg, 1e-15);
  x[servo_state(Control::outer_flaps)] = 20 * kDeg;
  EXPECT_NEAR(servo_target(m, d, Control::left_outer_aileron, 0, x.data(), 10 * kDeg, {}), 10 * kDeg, 1e-15);
  EXPECT_NEAR(servo_target(m, d, Control::left_inner_aileron, 0, x.data(), 10 * kDeg, {}), 10 * kDeg, 1e-15);
}

}  // namespace
}  // namespace b747::aircraft
