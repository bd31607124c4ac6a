// The servos of the configured 747: every one of the 30 Table A1 channels has finite stops, a
// positive rate limit and a lag bandwidth, taken from config/b747_100_200.yaml, and the servo
// law moves at them; the stabiliser at the paper's 0.5 deg/s (Sec. V.B).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "aircraft/servos.h"
#include "plant_fixture.h"

namespace b747::aircraft {
namespace {

using test::kDeg;
using test::model;
using test::params;

// The stops, rates and time constant the config gives a channel, in the model's units.
Servo configured(Control c) {
  Servo s;
  if (is_surface(c)) {
    const SurfaceServoParams& p = params().servos.servo[c];
    s.min = p.min_deg * kDeg;
    s.max = p.max_deg * kDeg;
    s.rate_up = s.rate_down = p.rate_deg_s * kDeg;
    s.time_constant_s = p.time_constant_s;
  } else if (is_engine(c)) {
    const EngineParams& e = params().engines;
    s.min = e.epr_idle;
    s.max = e.epr_max;
    s.rate_up = e.epr_rate_up_per_s;
    s.rate_down = e.epr_rate_down_per_s;
    s.time_constant_s = e.time_constant_s;
  } else {
    s.min = 0.0;
    s.max = 1.0;
    s.rate_up = s.rate_down = params().gear.rate_per_s;
    s.time_constant_s = params().gear.time_constant_s;
  }
  return s;
}

TEST(PlantServoConfig, EveryChannelHasStopsRateAndBandwidthFromTheConfig) {
  const Data d = make_data(model());
  std::size_t channels = 0;
  for (Control c : all_controls()) {
    ++channels;
    const Servo& s = model().servos[c];
    const Servo want = configured(c);
    EXPECT_TRUE(std::isfinite(s.min) && std::isfinite(s.max)) << name(c);
    EXPECT_LT(s.min, s.max) << name(c);
    EXPECT_TRUE(std::isfinite(s.rate_up) && s.rate_up > 0.0) << name(c);
    EXPECT_TRUE(std::isfinite(s.rate_down) && s.rate_down > 0.0) << name(c);
    EXPECT_TRUE(std::isfinite(s.time_constant_s) && s.time_constant_s > 0.0) << name(c);
    EXPECT_DOUBLE_EQ(s.min, want.min) << name(c);
    EXPECT_DOUBLE_EQ(s.max, want.max) << name(c);
    EXPECT_DOUBLE_EQ(s.rate_up, want.rate_up) << name(c);
    EXPECT_DOUBLE_EQ(s.rate_down, want.rate_down) << name(c);
    EXPECT_DOUBLE_EQ(s.time_constant_s, want.time_constant_s) << name(c);

    // The servo law moves at those numbers (calm air, no blowdown; flaps out so that the
    // outboard ailerons are not locked out): full-travel steps run at the rate limit or, if the
    // lag asks for less, at travel/tau; a small step at mid-travel follows the lag, 1/tau rad/s.
    State x{};
    x[servo_state(Control::outer_flaps)] = 20.0 * kDeg;
    const double travel = want.max - want.min;
    x[servo_state(c)] = want.min;
    EXPECT_NEAR(servo_rate(model(), d, c, 0.0, x.data(), want.max, ServoAir{}),
                std::min(travel / want.time_constant_s, want.rate_up), 1e-12)
        << name(c);
    x[servo_state(c)] = want.max;
    EXPECT_NEAR(servo_rate(model(), d, c, 0.0, x.data(), want.min, ServoAir{}),
                -std::min(travel / want.time_constant_s, want.rate_down), 1e-12)
        << name(c);
    const double mid = 0.5 * (want.min + want.max), small = 1e-4 * want.rate_up * want.time_constant_s;
    x[servo_state(c)] = mid;
    EXPECT_NEAR(servo_rate(model(), d, c, 0.0, x.data(), mid + small, ServoAir{}) / small,
                1.0 / want.time_constant_s, 1e-6 / want.time_constant_s)
        << name(c);
  }
  EXPECT_EQ(channels, 30u);  // Table A1
}

// "The stabilizer surface has a maximum deflection rate of 0.5 deg/s" (the paper, Sec. V.B).
TEST(PlantServoConfig, StabiliserMovesAtThePapersHalfDegreePerSecond) {
  EXPECT_EQ(params().servos.servo[Control::stabilizer].rate_deg_s, 0.5);
  const Data d = make_data(model());
  State x{};
  EXPECT_NEAR(servo_rate(model(), d, Control::stabilizer, 0.0, x.data(), -10.0 * kDeg, ServoAir{}), -0.5 * kDeg, 1e-15);
  EXPECT_NEAR(servo_rate(model(), d, Control::stabilizer, 0.0, x.data(), 3.0 * kDeg, ServoAir{}), 0.5 * kDeg, 1e-15);
}

}  // namespace
}  // namespace b747::aircraft
