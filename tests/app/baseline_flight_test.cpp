// The baseline autopilot flying the nonlinear 747 (RK4 at 100 Hz, the autopilot at 10 Hz on the
// Table 2 outputs): step responses of its loops, the paper's trajectory with light turbulence and
// the Table 2 sensor noise, and the paper's two faults, under which it must fail the way the
// paper's benchmark autopilot does (Figs. 6 and 9: grey).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <optional>
#include <vector>

#include "aircraft/aircraft_params.h"
#include "aircraft/dryden.h"
#include "aircraft/model.h"
#include "aircraft/sensors.h"
#include "aircraft/trim.h"
#include "app/baseline_flight.h"
#include "app/config_error.h"
#include "app/config_reader.h"
#include "app/references.h"
#include "paper_condition.h"
#include "paper_model.h"

namespace b747::app {
namespace {

using aircraft::Control;
using aircraft::Output;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTick = 0.01;
constexpr int kTicksPerStep = 10;  // the autopilot runs at 10 Hz

const aircraft::Model& model() { return test::paper_model(); }

const control::BaselineParams& gains() {
  static const auto p = load_config<control::BaselineParams>(std::string(B747SIM_SOURCE_DIR) +
                                                             "/config/baseline_autopilot.yaml");
  return p;
}

// The paper's initial condition: 980 m, 92.6 m/s, heading 180 deg, flaps 20 (scenarios/*.yaml).
aircraft::TrimResult paper_trim(const aircraft::Data& data) {
  return aircraft::trim(model(), data, test::paper_condition());
}

struct Sample {
  double t_s;
  aircraft::FlightState truth;
  aircraft::Outputs measured;
  aircraft::Commands u;
  Setpoints ref;
};

struct FlightSetup {
  double duration_s = 300;
  std::vector<ReferenceEvent> references;
  std::optional<aircraft::FaultSpec> fault;
  double fault_t_s = 18;
  aircraft::TurbulenceIntensity turbulence = aircraft::TurbulenceIntensity::off;
  bool noise = false;
  // bypasses the outer loops when set: the attitude loops on their own
  std::function<void(control::BaselineInputs&, double t_s)> modes;
};

// Flies the nonlinear plant with the autopilot; one sample per autopilot step. Stops early when
// the plant leaves its envelope (recorded in `left_envelope`).
struct FlightRecord {
  std::vector<Sample> samples;
  bool left_envelope = false;
};

FlightRecord fly(const FlightSetup& setup) {
  aircraft::Data data = aircraft::make_data(model());
  const aircraft::TrimResult trim = paper_trim(data);
  aircraft::State x = trim.x;
  const ReferenceSchedule schedule({.h_m = 980, .psi_rad = std::numbers::pi, .V_tas_mps = 92.6},
                                   setup.references);
  control::BaselineAutopilot ap(gains(), group_commands(trim.u));
  aircraft::SensorModel sensors({.noise_enabled = setup.noise}, 1);
  aircraft::DrydenTurbulence turbulence({.intensity = setup.turbulence}, model().span_m, kTick, 1);
  aircraft::Gust gust;
  aircraft::Commands u = trim.u;
  FlightRecord rec;
  const auto n_ticks = static_cast<long>(std::llround(setup.duration_s / kTick));
  const auto fault_tick = static_cast<long>(std::llround(setup.fault_t_s / kTick));
  std::array<double, aircraft::kNumStates> k1, k2, k3, k4, xt;
  for (long k = 0; k < n_ticks; ++k) {
    const double t = static_cast<double>(k) * kTick;
    const aircraft::FlightState fs = aircraft::observe(model(), data, x.data(), gust);
    const aircraft::Outputs y = sensors.measure(aircraft::true_outputs(fs));
    if (k % kTicksPerStep == 0) {
      const Setpoints ref = schedule.at(t);
      control::BaselineInputs in = baseline_inputs(y, ref);
      if (setup.modes) setup.modes(in, t);
      u = spread_commands(trim.u, ap.step(in, kTicksPerStep * kTick));
      rec.samples.push_back({t, fs, y, u, ref});
    }
    if (setup.fault && k == fault_tick) aircraft::activate_fault(model(), data, *setup.fault, t, x.data());
    gust = turbulence.step(fs.V_tas_mps, fs.h_m);
    // classical RK4 with the commands and the gust held over the tick
    auto f = [&](const double* xs, double ts, double* xdot) {
      return aircraft::derivatives(model(), data, ts, xs, u, gust, xdot);
    };
    aircraft::Status status = f(x.data(), t, k1.data());
    for (std::size_t i = 0; i < x.size(); ++i) xt[i] = x[i] + 0.5 * kTick * k1[i];
    f(xt.data(), t + 0.5 * kTick, k2.data());
    for (std::size_t i = 0; i < x.size(); ++i) xt[i] = x[i] + 0.5 * kTick * k2[i];
    f(xt.data(), t + 0.5 * kTick, k3.data());
    for (std::size_t i = 0; i < x.size(); ++i) xt[i] = x[i] + kTick * k3[i];
    f(xt.data(), t + kTick, k4.data());
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] += kTick / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    if (status != aircraft::Status::ok) {
      rec.left_envelope = true;
      break;
    }
  }
  return rec;
}

double heading_deg(const Sample& s) { return s.measured[Output::psi] / kDeg; }

// Overshoot past the final target, as a fraction of the step, and the time after which the
// response stays within `band` of the target.
struct StepMetrics {
  double overshoot_fraction = 0, settle_s = 0, final_error = 0;
};
StepMetrics step_metrics(const FlightRecord& r, double t0, double from, double to, double band,
                         const std::function<double(const Sample&)>& value) {
  StepMetrics m;
  double peak = 0;
  const double sign = to > from ? 1.0 : -1.0;
  for (const Sample& s : r.samples) {
    if (s.t_s < t0) continue;
    const double v = value(s);
    peak = std::max(peak, sign * (v - to));
    if (std::abs(v - to) > band) m.settle_s = s.t_s - t0;
    m.final_error = v - to;
  }
  m.overshoot_fraction = peak / std::abs(to - from);
  return m;
}

// The grouping against the plant itself: each grouped increment moves the aircraft the way the
// autopilot's signs assume (elevator +: nose down; aileron +: right roll; spoiler +: right wing's
// panels, right roll; rudder +: nose left; EPR +: faster).
TEST(BaselineFlight, GroupedCommandsActOnThePlantWithTheAutopilotsSigns) {
  aircraft::Data data = aircraft::make_data(model());
  const aircraft::TrimResult trim = paper_trim(data);
  // servos at the commanded positions, so the surface effect shows in the accelerations at once
  auto accelerations = [&](const control::BaselineCommands& inc) {
    const aircraft::Commands u = spread_commands(trim.u, inc);
    aircraft::State x = trim.x;
    for (Control c : aircraft::all_controls()) x[aircraft::kFirstServo + aircraft::index(c)] = u[c];
    std::array<double, aircraft::kNumStates> xdot{};
    aircraft::derivatives(model(), data, 0.0, x.data(), u, {}, xdot.data());
    return xdot;
  };
  const auto base = accelerations({});
  auto change = [&](const control::BaselineCommands& inc, std::size_t state) {
    return accelerations(inc)[state] - base[state];
  };
  EXPECT_LT(change({.elevator_rad = 1 * kDeg}, aircraft::kQ), 0.0);
  EXPECT_GT(change({.aileron_rad = 1 * kDeg}, aircraft::kP), 0.0);
  EXPECT_GT(change({.roll_spoiler_rad = 10 * kDeg}, aircraft::kP), 0.0);
  EXPECT_LT(change({.roll_spoiler_rad = -10 * kDeg}, aircraft::kP), 0.0);
  EXPECT_LT(change({.rudder_rad = 1 * kDeg}, aircraft::kR), 0.0);
  EXPECT_GT(change({.epr = 0.05}, aircraft::kU), 0.0);
}

TEST(BaselineFlight, GroupingIsTheInverseOfTheSpreadAndTouchesNothingElse) {
  aircraft::Data data = aircraft::make_data(model());
  const aircraft::TrimResult trim = paper_trim(data);
  const control::BaselineCommands inc{.elevator_rad = 0.01, .aileron_rad = 0.02,
                                      .roll_spoiler_rad = -0.3, .rudder_rad = 0.03, .epr = 0.04};
  const aircraft::Commands u = spread_commands(trim.u, inc);
  const control::BaselineCommands g = group_commands(u), g0 = group_commands(trim.u);
  EXPECT_NEAR(g.elevator_rad - g0.elevator_rad, inc.elevator_rad, 1e-15);
  EXPECT_NEAR(g.aileron_rad - g0.aileron_rad, inc.aileron_rad, 1e-15);
  EXPECT_NEAR(g.roll_spoiler_rad - g0.roll_spoiler_rad, inc.roll_spoiler_rad, 1e-15);
  EXPECT_NEAR(g.rudder_rad - g0.rudder_rad, inc.rudder_rad, 1e-15);
  EXPECT_NEAR(g.epr - g0.epr, inc.epr, 1e-15);
  EXPECT_DOUBLE_EQ(u[Control::right_outer_aileron] - trim.u[Control::right_outer_aileron], -0.02);
  EXPECT_DOUBLE_EQ(u[Control::spoiler_03], 0.3);  // left wing panel #3 up for a left roll
  EXPECT_DOUBLE_EQ(u[Control::spoiler_10], trim.u[Control::spoiler_10]);
  for (Control c : {Control::stabilizer, Control::inner_flaps, Control::outer_flaps, Control::landing_gear,
                    Control::spoiler_05, Control::spoiler_06, Control::spoiler_07, Control::spoiler_08})
    EXPECT_EQ(u[c], trim.u[c]) << aircraft::name(c);
}

TEST(BaselineFlight, EngagedInTrimItCommandsTheTrim) {
  aircraft::Data data = aircraft::make_data(model());
  const aircraft::TrimResult trim = paper_trim(data);
  BaselineFlight flight(gains(), trim.u);
  const aircraft::Outputs y = aircraft::true_outputs(aircraft::observe(model(), data, trim.x.data()));
  const Setpoints refs{.h_m = y[Output::h], .psi_rad = y[Output::psi], .V_tas_mps = y[Output::V_tas]};
  for (int k = 0; k < 10; ++k) {
    const aircraft::Commands& u = flight.step(y, refs, 0.1);
    // to rounding: the trim's bank and sideslip are zero to ~1e-16
    for (Control c : aircraft::all_controls()) EXPECT_NEAR(u[c], trim.u[c], 1e-12) << aircraft::name(c);
  }
}

// The autopilot flies increments around trim: limits that leave the trim outside are the
// configuration's fault, reported by key, every one at once.
TEST(BaselineFlight, LimitsThatExcludeTheTrimAreAConfigurationError) {
  aircraft::Data data = aircraft::make_data(model());
  const aircraft::TrimResult trim = paper_trim(data);
  control::BaselineParams narrow = gains();
  narrow.pitch.elevator_max_deg = trim.u[Control::left_inner_elevator] / kDeg - 0.5;
  narrow.speed.epr_max = trim.u[Control::engine_1] - 0.05;
  try {
    BaselineFlight flight(narrow, trim.u);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.errors().size(), 2u);
    EXPECT_EQ(e.errors()[0].rfind("controller.baseline: pitch.elevator_min_deg, pitch.elevator_max_deg: the trimmed "
                                  "elevator", 0), 0u) << e.errors()[0];
    EXPECT_EQ(e.errors()[1].rfind("controller.baseline: speed.epr_min, speed.epr_max: the trimmed EPR", 0), 0u)
        << e.errors()[1];
  }
  EXPECT_NO_THROW(BaselineFlight(gains(), trim.u));
}

TEST(BaselineFlight, BankStepOf20DegSettlesWithoutOvershoot) {
  FlightSetup setup;
  setup.duration_s = 60;
  setup.modes = [](control::BaselineInputs& in, double t) {
    in.lateral_mode = control::BaselineLateralMode::bank;
    in.phi_ref_rad = t >= 5 ? 20 * kDeg : 0.0;
  };
  const FlightRecord r = fly(setup);
  ASSERT_FALSE(r.left_envelope);
  const StepMetrics m = step_metrics(r, 5, 0, 20, 1.0, [](const Sample& s) { return s.truth.phi_rad / kDeg; });
  std::printf("bank step 20 deg: overshoot %.1f %%, within 1 deg after %.1f s, final error %.2f deg\n",
              100 * m.overshoot_fraction, m.settle_s, m.final_error);
  EXPECT_LE(m.overshoot_fraction, 0.10);
  EXPECT_LT(m.settle_s, 20.0);
  EXPECT_LT(std::abs(m.final_error), 0.2);
}

TEST(BaselineFlight, AltitudeStepIsCaptured) {
  FlightSetup setup;
  setup.duration_s = 120;
  setup.references = {{.t_s = 5, .h_m = 1030.0}};
  const FlightRecord r = fly(setup);
  ASSERT_FALSE(r.left_envelope);
  const StepMetrics m = step_metrics(r, 5, 980, 1030, 1.0, [](const Sample& s) { return s.truth.h_m; });
  std::printf("altitude step +50 m: overshoot %.1f %%, within 1 m after %.1f s, final error %.2f m\n",
              100 * m.overshoot_fraction, m.settle_s, m.final_error);
  EXPECT_LE(m.overshoot_fraction, 0.05);
  EXPECT_LT(m.settle_s, 60.0);
  EXPECT_LT(std::abs(m.final_error), 0.3);
}

TEST(BaselineFlight, AirspeedStepIsTrackedOnThrottleWhileAltitudeHolds) {
  FlightSetup setup;
  setup.duration_s = 120;
  setup.references = {{.t_s = 5, .V_tas_mps = 97.6}};
  const FlightRecord r = fly(setup);
  ASSERT_FALSE(r.left_envelope);
  const StepMetrics m = step_metrics(r, 5, 92.6, 97.6, 0.5, [](const Sample& s) { return s.truth.V_tas_mps; });
  double worst_h = 0;
  for (const Sample& s : r.samples) worst_h = std::max(worst_h, std::abs(s.truth.h_m - 980));
  std::printf("airspeed step +5 m/s: overshoot %.1f %%, within 0.5 m/s after %.1f s, final error %.2f m/s, "
              "altitude within %.2f m\n", 100 * m.overshoot_fraction, m.settle_s, m.final_error, worst_h);
  EXPECT_LE(m.overshoot_fraction, 0.10);
  EXPECT_LT(m.settle_s, 60.0);
  EXPECT_LT(std::abs(m.final_error), 0.1);
  EXPECT_LT(worst_h, 5.0);
}

TEST(BaselineFlight, HeadingStepIsCapturedWithCoordinatedTurn) {
  FlightSetup setup;
  setup.duration_s = 90;
  setup.references = {{.t_s = 5, .psi_deg = 210.0}};
  const FlightRecord r = fly(setup);
  ASSERT_FALSE(r.left_envelope);
  const StepMetrics m = step_metrics(r, 5, 180, 210, 1.0, heading_deg);
  double worst_beta = 0;
  for (const Sample& s : r.samples) worst_beta = std::max(worst_beta, std::abs(s.truth.beta_rad / kDeg));
  std::printf("heading step +30 deg: overshoot %.1f %%, within 1 deg after %.1f s, final error %.2f deg, "
              "|beta| <= %.2f deg\n", 100 * m.overshoot_fraction, m.settle_s, m.final_error, worst_beta);
  EXPECT_LE(m.overshoot_fraction, 0.05);
  EXPECT_LT(m.settle_s, 45.0);
  EXPECT_LT(std::abs(m.final_error), 0.2);
  EXPECT_LT(worst_beta, 2.0);
}

// The paper's trajectory: heading 180 -> 300 deg at 100 s, descent 980 -> 100 m at 200 s.
FlightSetup paper_flight() {
  FlightSetup s;
  s.duration_s = 300;
  s.references = {{.t_s = 100, .psi_deg = 300.0}, {.t_s = 200, .h_m = 100.0}};
  s.turbulence = aircraft::TurbulenceIntensity::light;
  s.noise = true;
  return s;
}

TEST(BaselineFlight, FliesThePaperTrajectoryInLightTurbulence) {
  FlightSetup setup = paper_flight();
  setup.duration_s = 400;  // 100 s past the paper's end, to see the altitude captured
  const FlightRecord r = fly(setup);
  ASSERT_FALSE(r.left_envelope);
  double level_h = 0, level_sq = 0, heading_at_200 = 0, min_h = 1e9, h_at_300 = 0, V_min = 1e9, V_max = 0;
  int level_n = 0;
  for (const Sample& s : r.samples) {
    if (s.t_s < 200) {
      level_h = std::max(level_h, std::abs(s.truth.h_m - 980));
      level_sq += (s.truth.h_m - 980) * (s.truth.h_m - 980);
      ++level_n;
    }
    if (s.t_s <= 200) heading_at_200 = heading_deg(s);
    if (std::abs(s.t_s - 300) < 1e-9) h_at_300 = s.truth.h_m;
    min_h = std::min(min_h, s.truth.h_m);
    V_min = std::min(V_min, s.truth.V_tas_mps);
    V_max = std::max(V_max, s.truth.V_tas_mps);
  }
  const double level_rms = std::sqrt(level_sq / level_n);
  const double final_h = r.samples.back().truth.h_m;
  std::printf("paper trajectory: |h - 980| <= %.2f m (rms %.2f m) before 200 s, heading %.2f deg at 200 s, "
              "h %.1f m at 300 s, lowest %.1f m, %.1f m at 400 s, V %.1f..%.1f m/s\n",
              level_h, level_rms, heading_at_200, h_at_300, min_h, final_h, V_min, V_max);
  // light turbulence moves the airspeed by about 1.9 m/s rms here: the altitude follows it
  EXPECT_LT(level_h, 15.0);
  EXPECT_LT(level_rms, 5.0);
  EXPECT_NEAR(heading_at_200, 300.0, 3.0);
  EXPECT_GT(min_h, 90.0);
  EXPECT_NEAR(final_h, 100.0, 3.0);
  EXPECT_GT(V_min, 85.0);
}

aircraft::FaultSpec elevator_lock(double position_deg) {
  return {.kind = aircraft::FaultKind::lock_in_place,
          .controls = {"right_inner_elevator", "left_inner_elevator", "right_outer_elevator",
                       "left_outer_elevator"},
          .position_deg = position_deg};
}

// scenarios/elevator_lock.yaml as written: +2.33 deg is trailing edge down here, a nose-down
// moment; the autopilot, without the stabiliser, dives through the altitude it should hold.
TEST(BaselineFlight, ElevatorLockLosesAltitudeHoldButStillTurns) {
  FlightSetup setup = paper_flight();
  setup.duration_s = 200;
  setup.fault = elevator_lock(2.33);
  const FlightRecord r = fly(setup);
  double worst_h = 0, heading_at_end = 0, elevator_cmd = 0;
  for (const Sample& s : r.samples) {
    worst_h = std::max(worst_h, std::abs(s.truth.h_m - s.ref.h_m));
    heading_at_end = heading_deg(s);
    elevator_cmd = s.u[Control::left_outer_elevator];
  }
  std::printf("elevator lock at +2.33 deg: worst |h - h_ref| %.1f m, elevator command %.1f deg, heading %.1f deg at %.0f s%s\n",
              worst_h, elevator_cmd / kDeg, heading_at_end, r.samples.back().t_s, r.left_envelope ? " (left the envelope)" : "");
  EXPECT_GT(worst_h, 200.0);  // the paper: human pilot intervention is required
  EXPECT_NEAR(elevator_cmd, -20 * kDeg, 1e-9);  // it asks for full nose-up and gets nothing
  EXPECT_NEAR(heading_at_end, 300.0, 5.0);  // the paper: the heading change is still performed
}

// The paper's description (an upward pitching moment): the same lock trailing edge up. The
// autothrottle's added thrust pitches the nose further up; the aircraft climbs away and stalls.
TEST(BaselineFlight, NoseUpElevatorLockClimbsAwayFromTheAltitude) {
  FlightSetup setup = paper_flight();
  setup.duration_s = 100;
  setup.fault = elevator_lock(-2.33);
  const FlightRecord r = fly(setup);
  double highest = 0, worst_theta = 0;
  for (const Sample& s : r.samples) {
    highest = std::max(highest, s.truth.h_m);
    worst_theta = std::max(worst_theta, s.truth.theta_rad / kDeg);
  }
  std::printf("elevator lock at -2.33 deg: highest %.0f m, pitch up to %.0f deg, %s at %.1f s\n", highest,
              worst_theta, r.left_envelope ? "left the envelope" : "still flying", r.samples.back().t_s);
  EXPECT_GT(highest, 1100.0);
  EXPECT_GT(worst_theta, 20.0);
}

TEST(BaselineFlight, RudderRunawayCannotBeHeldWithFullAileronsAndSpoilers) {
  FlightSetup setup = paper_flight();
  setup.duration_s = 100;
  setup.fault = aircraft::FaultSpec{.kind = aircraft::FaultKind::runaway,
                                    .controls = {"upper_rudder", "lower_rudder"},
                                    .target_deg = -25, .rate_deg_s = 50};
  const FlightRecord r = fly(setup);
  double worst_heading = 0, saturated_s = 0;
  for (const Sample& s : r.samples) {
    worst_heading = std::max(worst_heading, std::abs(heading_deg(s) - 180.0));
    const double aileron = 0.5 * (s.u[Control::left_inner_aileron] - s.u[Control::right_inner_aileron]);
    const bool full = std::abs(aileron) >= 20 * kDeg - 1e-9 &&
                      std::max(s.u[Control::spoiler_01], s.u[Control::spoiler_12]) >= 45 * kDeg - 1e-9;
    if (full) saturated_s += kTicksPerStep * kTick;
  }
  std::printf("rudder runaway to -25 deg: worst heading error %.1f deg, ailerons and spoilers full for %.1f s%s\n",
              worst_heading, saturated_s, r.left_envelope ? " (left the envelope)" : "");
  EXPECT_GT(worst_heading, 20.0);  // the paper: the autopilot cannot hold the heading
  EXPECT_GT(saturated_s, 10.0);    // not even with full ailerons and spoilers
}

}  // namespace
}  // namespace b747::app
