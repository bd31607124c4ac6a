// What the faults do to the forces, not only to the stored parameters, on the configured 747 at
// the paper's trim: loss of effectiveness scales a surface's aerodynamic increment and an
// engine's thrust, a failed engine gives no thrust after it has wound down, and a separated
// engine takes lift and adds drag at its wing station and changes the inertia tensor. Expected
// values come from the config numbers, worked out here.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "aircraft/plant.h"
#include "aircraft/propulsion.h"
#include "aircraft/trim.h"
#include "plant_fixture.h"

namespace b747::aircraft {
namespace {

using test::coefficients;
using test::Coefficients;
using test::kDeg;
using test::model;
using test::paper_condition;
using test::params;

FaultSpec fault(FaultKind k, std::vector<std::string> controls, double effectiveness = 1.0) {
  FaultSpec f;
  f.kind = k;
  f.controls = std::move(controls);
  f.effectiveness = effectiveness;
  return f;
}

Coefficients minus(const Coefficients& a, const Coefficients& b) {
  return {a.CL - b.CL, a.CD - b.CD, a.CY - b.CY, a.Cl - b.Cl, a.Cm - b.Cm, a.Cn - b.Cn};
}

const TrimResult& paper_trim() {
  static const TrimResult t = trim(model(), make_data(model()), paper_condition());
  return t;
}

TEST(PlantFaultEffects, LossOfEffectivenessScalesTheSurfaceIncrement) {
  const double k = 0.3, de = 5.0 * kDeg, ds = 10.0 * kDeg, dr = 5.0 * kDeg;
  Data d = make_data(model());
  State x0 = paper_trim().x;  // the three surfaces at zero (the trim has them within 1e-15)
  for (Control c : {Control::right_inner_elevator, Control::spoiler_10, Control::upper_rudder})
    x0[servo_state(c)] = 0.0;
  State x_surfaces = x0, x_rudder = x0;
  x_surfaces[servo_state(Control::right_inner_elevator)] = de;
  x_surfaces[servo_state(Control::spoiler_10)] = ds;
  x_rudder[servo_state(Control::upper_rudder)] = dr;
  const Coefficients base = coefficients(model(), d, x0);
  const Coefficients healthy_rudder = minus(coefficients(model(), d, x_rudder), base);
  State x = x0;
  activate_fault(model(), d,
                 fault(FaultKind::loss_of_effectiveness, {"right_inner_elevator", "spoiler_10", "upper_rudder"}, k),
                 10.0, x.data());
  ASSERT_EQ(coefficients(model(), d, x0).CL, base.CL);  // surfaces at zero: no change
  const Coefficients surfaces = minus(coefficients(model(), d, x_surfaces), base);
  const Coefficients rudder = minus(coefficients(model(), d, x_rudder), base);

  // Flaps 20: the FC2 set. Right inner elevator: half the inboard share of C_Lde and C_mde, its
  // lift at +elevator_inboard_y_m; spoiler 10: its per-rad lift and drag at its station.
  const auto& a = params().aero.approach;
  const auto& s = params().aero.surfaces;
  const double b = params().geometry.span_m;
  const double e_share = 0.5 * s.elevator_inboard_share;
  const auto& panel = s.spoilers[9];
  const double elevator_CL = k * e_share * a.CL_de * de, spoiler_CL = k * panel.CL_per_rad * ds;
  const double spoiler_CD = k * panel.CD_per_rad * ds;
  EXPECT_NEAR(surfaces.CL, elevator_CL + spoiler_CL, 1e-9);
  EXPECT_NEAR(surfaces.CD, spoiler_CD, 1e-9);
  EXPECT_NEAR(surfaces.Cm, k * e_share * a.Cm_de * de, 1e-9);
  EXPECT_NEAR(surfaces.Cl, -(elevator_CL * s.elevator_inboard_y_m + spoiler_CL * panel.y_m) / b, 1e-9);
  EXPECT_NEAR(surfaces.Cn, spoiler_CD * panel.y_m / b, 1e-9);
  EXPECT_NEAR(surfaces.CY, 0.0, 1e-12);
  // Upper rudder: its force share of CY_dr (a side force, the same in stability and body axes);
  // its roll and yaw are the healthy ones times the factor.
  EXPECT_NEAR(rudder.CY, k * s.rudder_upper_force_share * a.CY_dr * dr, 1e-9);
  EXPECT_NEAR(rudder.Cn, k * healthy_rudder.Cn, 1e-12);
  EXPECT_NEAR(rudder.Cl, k * healthy_rudder.Cl, 1e-12);
  EXPECT_LT(rudder.Cn, 0.0);  // still yaws left (CR-2144 sign), only weaker
}

// Loss of effectiveness on an engine scales its thrust; the lost thrust of a right engine yaws
// the nose right.
TEST(PlantFaultEffects, LossOfEffectivenessScalesTheEngineThrust) {
  Data d = make_data(model());
  State x = paper_trim().x;
  const FlightState before = observe(model(), d, x.data());
  const PropulsionLoads p0 = propulsion_loads(model(), d, x.data(), before.mach, before.h_m);
  activate_fault(model(), d, fault(FaultKind::loss_of_effectiveness, {"engine_3"}, 0.4), 10.0, x.data());
  const FlightState after = observe(model(), d, x.data());
  const PropulsionLoads p1 = propulsion_loads(model(), d, x.data(), after.mach, after.h_m);
  EXPECT_NEAR(after.thrust_N[2], 0.4 * before.thrust_N[2], 1e-9);
  for (std::size_t i : {0u, 1u, 3u}) EXPECT_EQ(after.thrust_N[i], before.thrust_N[i]) << i;
  const double dT = after.thrust_N[2] - before.thrust_N[2];
  const auto& mount = params().engines.mounts[2];
  const double xi = params().engines.thrust_inclination_deg * kDeg;
  EXPECT_NEAR(p1.moment_cg_b_Nm.z() - p0.moment_cg_b_Nm.z(), -mount.position_b_m[1] * std::cos(xi) * dT, 1e-6);
  EXPECT_GT(p1.moment_cg_b_Nm.z() - p0.moment_cg_b_Nm.z(), 0.0);
}

// engine_failure: no thrust at once, the EPR winds down to idle with the servo lag (the
// spool-down rate limit does not act below 0.25 EPR above idle), and the thrust stays zero there.
TEST(PlantFaultEffects, FailedEngineGivesNoThrustAfterSpoolDown) {
  Data d = make_data(model());
  const TrimResult& t = paper_trim();
  State x = t.x;
  const double epr0 = x[servo_state(Control::engine_2)];
  activate_fault(model(), d, fault(FaultKind::engine_failure, {"engine_2"}), 0.0, x.data());
  EXPECT_EQ(observe(model(), d, x.data()).thrust_N[1], 0.0);
  State xdot{};
  ASSERT_EQ(derivatives(model(), d, 0.0, x.data(), t.u, Gust{}, xdot.data()), Status::ok);
  EXPECT_LT(xdot[kR], 0.0);  // left engine dead: nose left

  const auto& e = params().engines;
  ASSERT_LT(epr0 - e.epr_idle, e.epr_rate_down_per_s * e.time_constant_s);
  const State x10 = test::rk4(model(), d, x, t.u, 0.0, 10.0, 0.01);
  const double epr10 = x10[servo_state(Control::engine_2)];
  EXPECT_NEAR(epr10 - e.epr_idle, (epr0 - e.epr_idle) * std::exp(-10.0 / e.time_constant_s), 1e-8);
  const FlightState fs = observe(model(), d, x10.data());
  EXPECT_EQ(fs.thrust_N[1], 0.0);
  // A working engine at that EPR would still give its idle thrust.
  EXPECT_GT(engine_thrust_N(model(), epr10, fs.mach, fs.h_m), 0.5 * e.idle_thrust_fraction * e.rated_thrust_N);
  EXPECT_GT(fs.thrust_N[0], 1e4);
}

// Engine 4 (right outboard) separates: the right wing loses lift and gains drag at the engine
// station (a right-wing-down roll and a nose-right yaw coefficient); the inertia about the new
// CG follows the parallel-axis theorem, worked out here term by term.
TEST(PlantFaultEffects, SeparatedEngineChangesWingStationAndInertia) {
  Data d = make_data(model());
  const TrimResult& t = paper_trim();
  State x = t.x;
  const Coefficients before = coefficients(model(), d, x);
  activate_fault(model(), d, fault(FaultKind::engine_separation, {"engine_4"}), 0.0, x.data());
  const Coefficients dc = minus(coefficients(model(), d, x), before);
  const auto& mount = params().engines.mounts[3];
  const double y_over_b = mount.position_b_m[1] / params().geometry.span_m;
  EXPECT_NEAR(dc.CL, mount.separation_CL, 1e-12);
  EXPECT_NEAR(dc.CD, mount.separation_CD, 1e-12);
  EXPECT_NEAR(dc.Cl, -mount.separation_CL * y_over_b, 1e-12);
  EXPECT_NEAR(dc.Cn, mount.separation_CD * y_over_b, 1e-12);
  EXPECT_GT(dc.Cl, 0.0);  // right wing down
  EXPECT_GT(dc.Cn, 0.0);  // nose right
  EXPECT_NEAR(dc.Cm, 0.0, 1e-12);
  EXPECT_NEAR(dc.CY, 0.0, 1e-12);
  State xdot{};
  ASSERT_EQ(derivatives(model(), d, 0.0, x.data(), t.u, Gust{}, xdot.data()), Status::ok);
  // The roll is not asserted here: the CG moves 0.42 m left, so the lift that still carries the
  // weight rolls left about as hard as the damaged wing rolls right.
  EXPECT_GT(xdot[kR], 0.0);  // thrust and drag lost on the right: nose right

  const auto& mp = params().mass;
  const double me = mount.mass_kg, M1 = mp.mass_kg - me;
  const double ex = mount.position_b_m[0], ey = mount.position_b_m[1], ez = mount.position_b_m[2];
  const double cx = -me * ex / M1, cy = -me * ey / M1, cz = -me * ez / M1;  // nominal CG at 0
  const Eigen::Matrix3d& I = d.mass.inertia_kgm2;
  EXPECT_NEAR(I(0, 0), mp.Ixx_kgm2 - me * (ey * ey + ez * ez) - M1 * (cy * cy + cz * cz), 1e-3);
  EXPECT_NEAR(I(1, 1), mp.Iyy_kgm2 - me * (ex * ex + ez * ez) - M1 * (cx * cx + cz * cz), 1e-3);
  EXPECT_NEAR(I(2, 2), mp.Izz_kgm2 - me * (ex * ex + ey * ey) - M1 * (cx * cx + cy * cy), 1e-3);
  EXPECT_NEAR(I(0, 2), -mp.Ixz_kgm2 + me * ex * ez + M1 * cx * cz, 1e-3);
  EXPECT_NEAR(I(0, 1), me * ex * ey + M1 * cx * cy, 1e-3);
  EXPECT_NEAR(I(1, 2), me * ey * ez + M1 * cy * cz, 1e-3);
  EXPECT_LT(I(0, 0), 0.9 * mp.Ixx_kgm2);  // an outboard engine is a tenth of the roll inertia
  EXPECT_TRUE((d.mass.inverse_inertia_kgm2 * I).isIdentity(1e-12));
}

}  // namespace
}  // namespace b747::aircraft
