// The baseline autopilot's logic: signs of every loop, command limits, anti-windup, the yaw
// damper's washout, the rates derived from the attitude angles, spoiler gearing, engagement.
#include "control/baseline_autopilot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace b747::control {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDt = 0.1;

BaselineParams test_params() {
  BaselineParams p;
  p.pitch = {.altitude_gain_per_s = 0.1, .climb_rate_max_mps = 8, .descent_rate_max_mps = 9,
             .vertical_accel_max_mps2 = 10,
             .vertical_speed_kp_rad_per_mps = 0.006, .vertical_speed_ki_rad_per_m = 0.001,
             .flight_path_feedforward = 1.0, .turn_pitch_gain = 0.2, .theta_min_deg = -10, .theta_max_deg = 15, .theta_kp = 1.5,
             .theta_ki_per_s = 0.3, .pitch_rate_gain_s = 1.0,
             .thrust_pitch_compensation_rad = 0.16, .elevator_min_deg = -20,
             .elevator_max_deg = 20};
  p.roll = {.heading_kp = 1.0, .bank_max_deg = 25, .bank_rate_max_deg_s = 30, .phi_kp = 2.0, .phi_ki_per_s = 0.1,
            .roll_rate_gain_s = 0.8, .aileron_max_deg = 20, .spoiler_deadband_deg = 5,
            .spoiler_gearing = 3, .spoiler_max_deg = 45};
  p.yaw = {.yaw_rate_gain_s = 1.5, .washout_tau_s = 3, .sideslip_gain = 0.5, .rudder_max_deg = 25};
  p.speed = {.kp_per_mps = 0.03, .ki_per_m = 0.003, .epr_min = 1.0, .epr_max = 1.5};
  p.rates = {.attitude_tau_s = 0.3, .altitude_tau_s = 1.0};
  return p;
}

const BaselineCommands kTrim{.elevator_rad = 1 * kDeg, .aileron_rad = 0, .roll_spoiler_rad = 0,
                             .rudder_rad = 0, .epr = 1.15};

// Straight and level in trim, every reference on its measured value.
BaselineInputs level() {
  return {.phi_rad = 0, .theta_rad = 5 * kDeg, .psi_rad = std::numbers::pi, .V_tas_mps = 92.6,
          .alpha_rad = 5 * kDeg, .beta_rad = 0, .h_m = 980,
          .h_ref_m = 980, .psi_ref_rad = std::numbers::pi, .V_ref_mps = 92.6};
}

TEST(BaselineAutopilot, EngagingInTrimMovesNothing) {
  BaselineAutopilot ap(test_params(), kTrim);
  for (int k = 0; k < 50; ++k) {
    const BaselineCommands u = ap.step(level(), kDt);
    EXPECT_DOUBLE_EQ(u.elevator_rad, 0.0);
    EXPECT_DOUBLE_EQ(u.aileron_rad, 0.0);
    EXPECT_DOUBLE_EQ(u.roll_spoiler_rad, 0.0);
    EXPECT_DOUBLE_EQ(u.rudder_rad, 0.0);
    EXPECT_DOUBLE_EQ(u.epr, 0.0);
  }
  EXPECT_NEAR(ap.status().theta_cmd_rad, 5 * kDeg, 1e-15);  // the pitch it found
}

TEST(BaselineAutopilot, BelowTheAltitudeItPitchesUpWithTrailingEdgeUpElevator) {
  BaselineAutopilot ap(test_params(), kTrim);
  ap.step(level(), kDt);
  BaselineInputs in = level();
  in.h_ref_m = 1000;  // 20 m above: climb at 0.1/s x 20 m = 2 m/s, reached after 2 steps at 10 m/s^2
  EXPECT_DOUBLE_EQ((ap.step(in, kDt), ap.status().vertical_speed_cmd_mps), 1.0);
  const BaselineCommands u = ap.step(in, kDt);
  EXPECT_DOUBLE_EQ(ap.status().vertical_speed_cmd_mps, 2.0);
  EXPECT_GT(ap.status().theta_cmd_rad, 5 * kDeg);
  EXPECT_LT(u.elevator_rad, 0.0);
}

TEST(BaselineAutopilot, DescentPitchIsTheFlightPathFedForward) {
  BaselineParams p = test_params();
  p.pitch.vertical_speed_ki_rad_per_m = 1e-9;  // integrator out of the way
  BaselineAutopilot ap(p, kTrim);
  BaselineInputs in = level();
  ap.step(in, kDt);
  in.h_ref_m = 100;
  for (int k = 1; k <= 200; ++k) {  // descending at the 9 m/s the autopilot asks for
    in.h_m = 980 - 9.0 * k * kDt;
    ap.step(in, kDt);
  }
  EXPECT_DOUBLE_EQ(ap.status().vertical_speed_cmd_mps, -9.0);
  EXPECT_NEAR(ap.status().vertical_speed_mps, -9.0, 1e-6);  // the filter start-up: 0.905^200 x 9
  EXPECT_NEAR(ap.status().theta_cmd_rad, 5 * kDeg - 9.0 / 92.6, 1e-6);
}

TEST(BaselineAutopilot, VerticalSpeedCommandSlewsAtTheAccelerationLimit) {
  BaselineParams p = test_params();
  p.pitch.vertical_accel_max_mps2 = 0.5;
  BaselineAutopilot ap(p, kTrim);
  BaselineInputs in = level();
  ap.step(in, kDt);
  in.h_ref_m = 100;
  for (int k = 1; k <= 200; ++k) {
    ap.step(in, kDt);
    EXPECT_NEAR(ap.status().vertical_speed_cmd_mps, -std::min(9.0, 0.05 * k), 1e-12);
  }
}

TEST(BaselineAutopilot, VerticalSpeedAndPitchCommandsStayWithinTheirLimits) {
  BaselineAutopilot ap(test_params(), kTrim);
  ap.step(level(), kDt);
  BaselineInputs in = level();
  in.h_ref_m = 100;
  for (int k = 0; k < 600; ++k) ap.step(in, kDt);  // the aircraft does not follow: windup test
  EXPECT_DOUBLE_EQ(ap.status().vertical_speed_cmd_mps, -9.0);
  EXPECT_DOUBLE_EQ(ap.status().theta_cmd_rad, -10 * kDeg);
  in.h_ref_m = 5000;
  for (int k = 0; k < 600; ++k) ap.step(in, kDt);
  EXPECT_DOUBLE_EQ(ap.status().vertical_speed_cmd_mps, 8.0);
  EXPECT_DOUBLE_EQ(ap.status().theta_cmd_rad, 15 * kDeg);
}

TEST(BaselineAutopilot, PitchAboveItsCommandAndNoseUpRateCallForTrailingEdgeDown) {
  BaselineAutopilot ap(test_params(), kTrim);
  ap.step(level(), kDt);
  BaselineInputs in = level();
  in.vertical_mode = BaselineVerticalMode::pitch;
  in.theta_ref_rad = 3 * kDeg;  // 2 deg below the pitch flown
  const double from_error = ap.step(in, kDt).elevator_rad;
  EXPECT_NEAR(from_error, (1.5 + 0.3 * kDt) * 2 * kDeg, 1e-12);  // P + one step of I
  // a nose-up rate adds more: theta rising at 1 deg/s
  BaselineAutopilot ap2(test_params(), kTrim);
  in.theta_ref_rad = 5 * kDeg;
  ap2.step(level(), kDt);
  in.theta_rad = 5.1 * kDeg;
  EXPECT_GT(ap2.step(in, kDt).elevator_rad, (1.5 + 0.3 * kDt) * 0.1 * kDeg);
}

TEST(BaselineAutopilot, ElevatorCommandStaysInsideTheAbsoluteLimits) {
  BaselineAutopilot ap(test_params(), kTrim);
  ap.step(level(), kDt);
  BaselineInputs in = level();
  in.vertical_mode = BaselineVerticalMode::pitch;
  in.theta_ref_rad = -30 * kDeg;  // clamped to -10 deg, and the aircraft does not follow
  double u = 0;
  for (int k = 0; k < 300; ++k) u = ap.step(in, kDt).elevator_rad;
  EXPECT_DOUBLE_EQ(ap.status().theta_cmd_rad, -10 * kDeg);
  EXPECT_DOUBLE_EQ(u + kTrim.elevator_rad, 20 * kDeg);
  // anti-windup: a pitch error of the other sign leaves the stop at once
  in.theta_ref_rad = 10 * kDeg;
  EXPECT_LT(ap.step(in, kDt).elevator_rad + kTrim.elevator_rad, 0.0);
}

TEST(BaselineAutopilot, HeadingToTheRightBanksRightWithinTheBankLimit) {
  BaselineAutopilot ap(test_params(), kTrim);
  ap.step(level(), kDt);
  BaselineInputs in = level();
  in.psi_ref_rad = std::numbers::pi + 10 * kDeg;
  EXPECT_GT(ap.step(in, kDt).aileron_rad, 0.0);
  for (int k = 0; k < 4; ++k) ap.step(in, kDt);  // past the bank rate limit (3 deg per step)
  EXPECT_NEAR(ap.status().phi_cmd_rad, 10 * kDeg, 1e-12);  // 1 deg bank per deg
  in.psi_ref_rad = std::numbers::pi + 120 * kDeg;  // the paper's 180 -> 300 deg turn
  for (int k = 0; k < 10; ++k) ap.step(in, kDt);
  EXPECT_DOUBLE_EQ(ap.status().phi_cmd_rad, 25 * kDeg);
}

TEST(BaselineAutopilot, HeadingErrorIsTakenTheShortWayRound) {
  BaselineAutopilot ap(test_params(), kTrim);
  BaselineInputs in = level();
  in.psi_rad = 170 * kDeg;
  in.psi_ref_rad = -170 * kDeg;  // 20 deg to the right, across the wrap
  for (int k = 0; k < 10; ++k) ap.step(in, kDt);
  EXPECT_NEAR(ap.status().phi_cmd_rad, 20 * kDeg, 1e-12);
  in.psi_rad = 350 * kDeg;  // unwrapped heading, reference 10 deg
  in.psi_ref_rad = 10 * kDeg;
  ap.step(in, kDt);
  EXPECT_NEAR(ap.status().phi_cmd_rad, 20 * kDeg, 1e-12);
}

TEST(BaselineAutopilot, BankModeFliesTheBankReferenceClamped) {
  BaselineAutopilot ap(test_params(), kTrim);
  BaselineInputs in = level();
  in.lateral_mode = BaselineLateralMode::bank;
  in.phi_ref_rad = -15 * kDeg;
  EXPECT_LT(ap.step(in, kDt).aileron_rad, 0.0);
  for (int k = 0; k < 5; ++k) ap.step(in, kDt);
  EXPECT_NEAR(ap.status().phi_cmd_rad, -15 * kDeg, 1e-12);
  in.phi_ref_rad = 40 * kDeg;
  for (int k = 0; k < 15; ++k) ap.step(in, kDt);
  EXPECT_DOUBLE_EQ(ap.status().phi_cmd_rad, 25 * kDeg);
}

TEST(BaselineAutopilot, BankCommandSlewsAtTheBankRateLimit) {
  BaselineAutopilot ap(test_params(), kTrim);
  BaselineInputs in = level();
  in.lateral_mode = BaselineLateralMode::bank;
  in.phi_ref_rad = 20 * kDeg;
  for (int k = 1; k <= 8; ++k) {
    ap.step(in, kDt);
    EXPECT_NEAR(ap.status().phi_cmd_rad, std::min(20.0, 3.0 * k) * kDeg, 1e-12);
  }
  in.phi_ref_rad = -20 * kDeg;  // and back, at the same rate
  ap.step(in, kDt);
  EXPECT_NEAR(ap.status().phi_cmd_rad, 17 * kDeg, 1e-12);
}

TEST(BaselineAutopilot, SpoilersJoinTheAileronsBeyondTheDeadband) {
  BaselineAutopilot ap(test_params(), kTrim);
  BaselineInputs in = level();
  in.lateral_mode = BaselineLateralMode::bank;
  in.phi_ref_rad = 2 * kDeg;  // aileron 2 x 2 deg + I: inside the 5 deg deadband
  BaselineCommands u = ap.step(in, kDt);
  EXPECT_LT(u.aileron_rad, 5 * kDeg);
  EXPECT_DOUBLE_EQ(u.roll_spoiler_rad, 0.0);
  // left roll far from the target: full left aileron, the left wing's spoilers full up
  in.phi_ref_rad = -25 * kDeg;
  for (int k = 0; k < 20; ++k) u = ap.step(in, kDt);
  EXPECT_DOUBLE_EQ(u.aileron_rad, -20 * kDeg);
  EXPECT_NEAR(u.roll_spoiler_rad, -3.0 * 15 * kDeg, 1e-12);  // gearing 3 beyond 5 deg: 45 deg
  // in between, proportional
  BaselineAutopilot ap2(test_params(), kTrim);
  in.phi_ref_rad = 4 * kDeg;  // bank command 3 deg (rate limit): aileron 6 deg + integral
  u = ap2.step(in, kDt);
  EXPECT_NEAR(u.roll_spoiler_rad, 3.0 * (u.aileron_rad - 5 * kDeg), 1e-12);
}

TEST(BaselineAutopilot, RollRateFromTheBankAngleDampsTheAilerons) {
  // the bank reference moves with the bank (no error), phi rising at 2 deg/s: the aileron
  // command is the damping term alone, against the roll
  BaselineAutopilot ap(test_params(), kTrim);
  BaselineInputs in = level();
  in.lateral_mode = BaselineLateralMode::bank;
  ap.step(in, kDt);
  double aileron = 0;
  for (int k = 1; k <= 80; ++k) {  // 8 s: the rate filter's start-up transient is gone
    in.phi_rad = in.phi_ref_rad = 2 * kDeg * k * kDt;
    aileron = ap.step(in, kDt).aileron_rad;
  }
  EXPECT_NEAR(ap.status().p_radps, 2 * kDeg, 1e-9);  // psi constant: p = phi_dot
  EXPECT_NEAR(aileron, -0.8 * 2 * kDeg, 1e-9);
}

TEST(BaselineAutopilot, BodyRatesFollowTheEulerKinematics) {
  BaselineAutopilot ap(test_params(), kTrim);
  BaselineInputs in = level();
  in.phi_rad = 20 * kDeg;
  in.theta_rad = 5 * kDeg;
  const double psi_dot = 3 * kDeg, theta_dot = 0.5 * kDeg;
  ap.step(in, kDt);
  for (int k = 1; k <= 60; ++k) {
    in.psi_rad = std::numbers::pi + psi_dot * k * kDt;
    in.theta_rad = 5 * kDeg + theta_dot * k * kDt;
    ap.step(in, kDt);
  }
  const double ph = in.phi_rad, th = in.theta_rad;
  EXPECT_NEAR(ap.status().p_radps, -psi_dot * std::sin(th), 1e-9);
  EXPECT_NEAR(ap.status().q_radps, theta_dot * std::cos(ph) + psi_dot * std::cos(th) * std::sin(ph), 1e-9);
  EXPECT_NEAR(ap.status().r_radps, psi_dot * std::cos(th) * std::cos(ph) - theta_dot * std::sin(ph), 1e-9);
}

TEST(BaselineAutopilot, YawDamperOpposesAYawRateAndWashesOutASteadyTurn) {
  BaselineAutopilot ap(test_params(), kTrim);
  BaselineInputs in = level();
  in.lateral_mode = BaselineLateralMode::bank;
  ap.step(in, kDt);
  const double psi_dot = 2 * kDeg;  // a steady nose-right yaw rate, coordinated (beta 0)
  double first = 0, last = 0;
  for (int k = 1; k <= 300; ++k) {
    in.psi_rad = std::numbers::pi + psi_dot * k * kDt;
    const double rudder = ap.step(in, kDt).rudder_rad;
    if (k == 3) first = rudder;
    last = rudder;
  }
  EXPECT_GT(first, 0.0);  // trailing edge left: nose-left moment against the nose-right rate
  EXPECT_LT(std::abs(last), 1e-4 * first);  // 30 s = 10 washout time constants later
}

TEST(BaselineAutopilot, SideslipFromTheRightCallsForRudderThatYawsTheNoseRight) {
  BaselineAutopilot ap(test_params(), kTrim);
  BaselineInputs in = level();
  ap.step(in, kDt);
  in.beta_rad = 2 * kDeg;
  EXPECT_NEAR(ap.step(in, kDt).rudder_rad, -0.5 * 2 * kDeg, 1e-12);
  in.beta_rad = -80 * kDeg;
  EXPECT_DOUBLE_EQ(ap.step(in, kDt).rudder_rad, 25 * kDeg);  // limited
}

TEST(BaselineAutopilot, AutothrottleAddsThrustWhenSlow) {
  BaselineAutopilot ap(test_params(), kTrim);
  ap.step(level(), kDt);
  BaselineInputs in = level();
  in.V_ref_mps = 95.6;  // 3 m/s slow
  EXPECT_NEAR(ap.step(in, kDt).epr, 0.03 * 3 + 0.003 * 3 * kDt, 1e-12);
}

TEST(BaselineAutopilot, MoreThrustComesWithTrailingEdgeDownElevator) {
  BaselineAutopilot ap(test_params(), kTrim);
  ap.step(level(), kDt);
  BaselineInputs in = level();
  in.V_ref_mps = 95.6;
  const BaselineCommands u = ap.step(in, kDt);
  EXPECT_GT(u.epr, 0.0);
  EXPECT_NEAR(u.elevator_rad, 0.16 * u.epr, 1e-15);  // pitch and altitude on their references
}

TEST(BaselineAutopilot, AutothrottleSaturatesWithoutWindup) {
  BaselineAutopilot ap(test_params(), kTrim);
  BaselineInputs in = level();
  in.V_ref_mps = 150;
  double epr = 0;
  for (int k = 0; k < 2000; ++k) epr = ap.step(in, kDt).epr;  // 200 s at the stop
  EXPECT_DOUBLE_EQ(epr + kTrim.epr, 1.5);
  in.V_ref_mps = 92.0;  // now 0.6 m/s fast: without anti-windup 200 s of integral would hold it
  epr = ap.step(in, kDt).epr;
  EXPECT_LT(epr + kTrim.epr, 1.5);
  for (int k = 0; k < 100; ++k) epr = ap.step(in, kDt).epr;
  EXPECT_LT(epr, 0.0);
}

TEST(BaselineAutopilot, ResetEngagesAgainFromTheNewPitch) {
  BaselineAutopilot ap(test_params(), kTrim);
  ap.step(level(), kDt);
  BaselineInputs in = level();
  in.theta_rad = 8 * kDeg;
  ap.reset();
  ap.step(in, kDt);
  EXPECT_NEAR(ap.status().theta_cmd_rad, 8 * kDeg, 1e-15);
}

TEST(BaselineAutopilot, RejectsATrimOutsideTheLimits) {
  BaselineCommands trim = kTrim;
  trim.epr = 1.6;
  EXPECT_THROW(BaselineAutopilot(test_params(), trim), std::invalid_argument);
  trim = kTrim;
  trim.rudder_rad = -30 * kDeg;
  EXPECT_THROW(BaselineAutopilot(test_params(), trim), std::invalid_argument);
}

}  // namespace
}  // namespace b747::control
