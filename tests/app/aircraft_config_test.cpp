// The plant built from config/b747_100_200.yaml (read by the strict app reader) against the
// published data: CR-2144 FC1/FC2 modes from the linearised nonlinear model, the trim at the
// paper's condition, the signs of every surface, and the consistency of the thrust line.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "aircraft/aerodynamics.h"
#include "aircraft/aircraft_params.h"
#include "aircraft/linearize.h"
#include "aircraft/model.h"
#include "aircraft/plant.h"
#include "aircraft/propulsion.h"
#include "aircraft/servos.h"
#include "aircraft/trim.h"
#include "app/config_reader.h"
#include "plant_fixture.h"

namespace b747::aircraft {
namespace {

using test::coefficients;
using test::Coefficients;
using test::kDeg;
using test::kFt;
using test::level;
using test::model;
using test::paper_condition;
using test::params;
using test::rk4;

struct Published {
  double phugoid_wn, phugoid_zeta, sp_wn, sp_zeta, spiral_inv_T, roll_inv_T, dr_wn, dr_zeta;
};

const Mode& find(const std::vector<Mode>& modes, ModeKind k) {
  for (const Mode& m : modes)
    if (m.kind == k) return m;
  ADD_FAILURE() << "mode not found: " << mode_name(k);
  static const Mode none;
  return none;
}

void expect_modes(const char* label, const std::vector<Mode>& modes, const Published& pub) {
  const Mode& ph = find(modes, ModeKind::phugoid);
  const Mode& sp = find(modes, ModeKind::short_period);
  const Mode& dr = find(modes, ModeKind::dutch_roll);
  const Mode& roll = find(modes, ModeKind::roll);
  const Mode& spiral = find(modes, ModeKind::spiral);
  std::printf("%s: phugoid %.4f/%.4f  SP %.4f/%.4f  DR %.4f/%.4f  roll 1/T %.4f  spiral 1/T %.5f\n",
              label, ph.wn_radps, ph.zeta, sp.wn_radps, sp.zeta, dr.wn_radps, dr.zeta,
              -roll.eigenvalue.real(), -spiral.eigenvalue.real());
  EXPECT_NEAR(ph.wn_radps, pub.phugoid_wn, 0.02 * pub.phugoid_wn) << label;
  EXPECT_NEAR(ph.zeta, pub.phugoid_zeta, 0.005) << label;
  EXPECT_NEAR(sp.wn_radps, pub.sp_wn, 0.02 * pub.sp_wn) << label;
  EXPECT_NEAR(sp.zeta, pub.sp_zeta, 0.02 * pub.sp_zeta) << label;
  EXPECT_NEAR(dr.wn_radps, pub.dr_wn, 0.02 * pub.dr_wn) << label;
  EXPECT_NEAR(dr.zeta, pub.dr_zeta, 0.02 * pub.dr_zeta) << label;
  EXPECT_NEAR(-roll.eigenvalue.real(), pub.roll_inv_T, 0.02 * pub.roll_inv_T) << label;
  EXPECT_NEAR(-spiral.eigenvalue.real(), pub.spiral_inv_T, 0.02 * pub.spiral_inv_T) << label;
}

// CR-2144 Table IX-5 / IX-9 (b747-data.md §5 [S]).
TEST(AircraftConfig, Fc2ModesMatchCr2144) {
  const Data d = make_data(model());
  const TrimResult t = trim(model(), d, level(0.0, 278.0 * kFt, 20.0, false));
  std::printf("FC2 trim: alpha %.3f deg, stab %.3f deg, EPR %.4f\n", t.alpha_rad / kDeg,
              t.u[Control::stabilizer] / kDeg, t.epr);
  const LinearModel lin = linearize(model(), d, t.x, t.u);
  EXPECT_LT(lin.max_step_disagreement, 1e-4);
  expect_modes("FC2", rigid_body_modes(lin), {0.127, 0.0228, 0.910, 0.629, 0.0465, 1.23, 0.746, 0.107});
}

// FC1 (flaps 30, gear down) meets the gate except phugoid frequency and Dutch-roll damping: the
// published trim (CL 1.76 = W/(qS) at alpha 8.5 deg) neglects the lift of the thrust, which at
// FC1's high thrust (CD 0.263, thrust line 11 deg to the flight path) carries 0.05 of CL. The
// nonlinear model trims 0.43 deg lower, and the stability axes the lateral data are given in
// turn with it (docs/aircraft-model.md, "FC1 gap"). Fc1LateralModesAtPublishedAlpha shows that
// the lateral data reproduce CR-2144 once the trim sits at the published alpha.
TEST(AircraftConfig, Fc1ModesMatchCr2144) {
  const Data d = make_data(model());
  const TrimResult t = trim(model(), d, level(0.0, 221.0 * kFt, 30.0, true));
  std::printf("FC1 trim: alpha %.3f deg, stab %.3f deg, EPR %.4f\n", t.alpha_rad / kDeg,
              t.u[Control::stabilizer] / kDeg, t.epr);
  const LinearModel lin = linearize(model(), d, t.x, t.u);
  EXPECT_LT(lin.max_step_disagreement, 1e-4);
  const std::vector<Mode> modes = rigid_body_modes(lin);
  const Mode& ph = find(modes, ModeKind::phugoid);
  const Mode& sp = find(modes, ModeKind::short_period);
  const Mode& dr = find(modes, ModeKind::dutch_roll);
  const Mode& roll = find(modes, ModeKind::roll);
  const Mode& spiral = find(modes, ModeKind::spiral);
  std::printf("FC1: phugoid %.4f/%.4f  SP %.4f/%.4f  DR %.4f/%.4f  roll 1/T %.4f  spiral 1/T %.5f\n",
              ph.wn_radps, ph.zeta, sp.wn_radps, sp.zeta, dr.wn_radps, dr.zeta,
              -roll.eigenvalue.real(), -spiral.eigenvalue.real());
  EXPECT_NEAR(ph.zeta, 0.0417, 0.005);
  EXPECT_NEAR(sp.wn_radps, 0.771, 0.02 * 0.771);
  EXPECT_NEAR(sp.zeta, 0.616, 0.02 * 0.616);
  EXPECT_NEAR(dr.wn_radps, 0.735, 0.02 * 0.735);
  EXPECT_NEAR(-roll.eigenvalue.real(), 1.11, 0.02 * 1.11);
  EXPECT_NEAR(-spiral.eigenvalue.real(), 0.0427, 0.02 * 0.0427);
}

// The same data with CR-2144's CL read as total lift (aerodynamic CL = 1.76 minus the thrust's
// share CD tan(alpha0 + xi), computed from the published numbers, not fitted): the trim lands on
// alpha0 = 8.5 deg and the lateral modes match to the gate.
TEST(AircraftConfig, Fc1LateralModesAtPublishedAlpha) {
  const double share = 0.263 * std::tan((8.5 + 2.5) * kDeg);
  AircraftParams p = params();
  p.aero.landing.CL = 1.76 - share;
  const Model m = build_model(p);
  const Data d = make_data(m);
  const TrimResult t = trim(m, d, level(0.0, 221.0 * kFt, 30.0, true));
  EXPECT_NEAR(t.alpha_rad / kDeg, 8.5, 0.1);  // CL 1.76 is W/(qS) = 1.765 to 3 digits
  const std::vector<Mode> modes = rigid_body_modes(linearize(m, d, t.x, t.u));
  const Mode& dr = find(modes, ModeKind::dutch_roll);
  EXPECT_NEAR(dr.wn_radps, 0.735, 0.02 * 0.735);
  EXPECT_NEAR(dr.zeta, 0.0878, 0.02 * 0.0878);
  EXPECT_NEAR(-find(modes, ModeKind::roll).eigenvalue.real(), 1.11, 0.02 * 1.11);
  EXPECT_NEAR(-find(modes, ModeKind::spiral).eigenvalue.real(), 0.0427, 0.02 * 0.0427);
}

// The stability-to-body rotation against CR-2144's own body-axis primed derivatives, FC2
// Table IX-8 (b747-data.md §4, §6.2 [S]): L' = (L + Ixz/Ix N) / (1 - Ixz^2/(Ix Iz)).
TEST(AircraftConfig, BodyAxisLateralDerivativesMatchTableIX8) {
  const AeroSet& s = model().approach;
  const double qbar = 92.2 * 47.880259;  // lb/ft^2 -> Pa (Table IX-3)
  const double V = 278.0 * kFt;
  const MassProperties& mp = model().nominal_mass;
  const double Ix = mp.inertia_kgm2(0, 0), Iz = mp.inertia_kgm2(2, 2), Ixz = -mp.inertia_kgm2(0, 2);
  const double qSb = qbar * model().wing_area_m2 * model().span_m, b_2V = model().span_m / (2 * V);
  const double den = 1.0 - Ixz * Ixz / (Ix * Iz);
  const auto primed_L = [&](double Cl, double Cn, double scale) {
    return (qSb * Cl / Ix + Ixz / Ix * qSb * Cn / Iz) * scale / den;
  };
  const auto primed_N = [&](double Cl, double Cn, double scale) {
    return (qSb * Cn / Iz + Ixz / Iz * qSb * Cl / Ix) * scale / den;
  };
  struct Row { const char* what; double model, table; };
  const Row rows[] = {
      {"L'beta", primed_L(s[Aero::Cl_beta], s[Aero::Cn_beta], 1.0), -1.63},
      {"N'beta", primed_N(s[Aero::Cl_beta], s[Aero::Cn_beta], 1.0), 0.247},
      {"L'p", primed_L(s[Aero::Cl_p], s[Aero::Cn_p], b_2V), -1.10},
      {"N'p", primed_N(s[Aero::Cl_p], s[Aero::Cn_p], b_2V), -0.125},
      {"L'r", primed_L(s[Aero::Cl_r], s[Aero::Cn_r], b_2V), 0.198},
      {"N'r", primed_N(s[Aero::Cl_r], s[Aero::Cn_r], b_2V), -0.229},
      {"L'da", primed_L(s[Aero::Cl_da], s[Aero::Cn_da], 1.0), 0.318},
      {"N'da", primed_N(s[Aero::Cl_da], s[Aero::Cn_da], 1.0), 0.0300},
      {"L'dr", primed_L(s[Aero::Cl_dr], s[Aero::Cn_dr], 1.0), 0.110},
      {"N'dr", primed_N(s[Aero::Cl_dr], s[Aero::Cn_dr], 1.0), -0.233},
  };
  for (const Row& r : rows) EXPECT_NEAR(r.model, r.table, 0.02 * std::fabs(r.table)) << r.what;
}

// The paper's initial condition (Sec. V): 980 m, 92.6 m/s, heading 180 deg; flaps 20 / gear up
// and the FC1/FC2 mass (docs/aircraft-model.md explains the choice).
TEST(AircraftConfig, TrimAtPaperCondition) {
  const Data d = make_data(model());
  const TrimResult t = trim(model(), d, paper_condition());
  EXPECT_LT(t.residual_norm, 1e-8);
  std::printf("paper trim: alpha %.3f deg, theta %.3f deg, stab %.3f deg, elevator %.3f deg, EPR %.4f,"
              " thrust/engine %.1f kN, iterations %d\n",
              t.alpha_rad / kDeg, t.theta_rad / kDeg, t.u[Control::stabilizer] / kDeg,
              t.u[Control::right_inner_elevator] / kDeg, t.epr,
              observe(model(), d, t.x.data()).thrust_N[0] / 1e3, t.iterations);
  EXPECT_NEAR(t.theta_rad, t.alpha_rad, 1e-9);  // level flight: gamma = 0
  EXPECT_NEAR(t.beta_rad, 0.0, 1e-12);
  EXPECT_NEAR(t.phi_rad, 0.0, 1e-9);
  const FlightState fs = observe(model(), d, t.x.data());
  EXPECT_NEAR(fs.psi_rad, std::numbers::pi, 1e-9);
  EXPECT_NEAR(fs.V_tas_mps, 92.6, 1e-9);
  EXPECT_NEAR(fs.h_m, 980.0, 1e-9);
  // All derivatives but position vanish: the run starts trimmed.
  State xdot{};
  derivatives(model(), d, 0.0, t.x.data(), t.u, Gust{}, xdot.data());
  for (std::size_t i = kU; i < kNumStates; ++i)
    if (i < kQuatW || i > kQuatZ) {
      EXPECT_NEAR(xdot[i], 0.0, 1e-8) << "state " << i;
    }
  // ... and 60 s of open-loop flight stay there.
  const State x60 = rk4(model(), d, t.x, t.u, 0.0, 60.0, 0.01);
  const FlightState f60 = observe(model(), d, x60.data());
  EXPECT_NEAR(f60.h_m, 980.0, 0.01);
  EXPECT_NEAR(f60.V_tas_mps, 92.6, 1e-3);
  EXPECT_NEAR(f60.x_north_m, -92.6 * 60.0, 0.01);
}

TEST(AircraftConfig, TrimSteadyTurnAndClimb) {
  const Data d = make_data(model());
  TrimSpec turn = paper_condition();
  turn.turn_rate_deg_s = 1.5;
  const TrimResult tt = trim(model(), d, turn);
  EXPECT_LT(tt.residual_norm, 1e-8);
  // Coordinated turn: tan(phi) close to V psi_dot / g (exact for beta = 0 and small theta).
  EXPECT_NEAR(std::tan(tt.phi_rad), 92.6 * 1.5 * kDeg / 9.80665, 0.01);
  const State x20 = rk4(model(), d, tt.x, tt.u, 0.0, 20.0, 0.01);
  const FlightState f20 = observe(model(), d, x20.data());
  EXPECT_NEAR(std::remainder(f20.psi_rad - (std::numbers::pi + 30.0 * kDeg), 2 * std::numbers::pi), 0.0, 1e-4);
  EXPECT_NEAR(f20.h_m, 980.0, 0.01);

  TrimSpec climb = paper_condition();
  climb.flight_path_deg = 3.0;
  const TrimResult tc = trim(model(), d, climb);
  EXPECT_LT(tc.residual_norm, 1e-8);
  EXPECT_NEAR(tc.theta_rad - tc.alpha_rad, 3.0 * kDeg, 1e-6);
  State xdot{};
  derivatives(model(), d, 0.0, tc.x.data(), tc.u, Gust{}, xdot.data());
  EXPECT_NEAR(-xdot[kZDown], 92.6 * std::sin(3.0 * kDeg), 1e-8);
  // Not exactly steady: the air thins by ~0.5 % over the 48 m climbed, so the aircraft falls
  // slowly behind the straight line.
  const State x10 = rk4(model(), d, tc.x, tc.u, 0.0, 10.0, 0.01);
  EXPECT_NEAR(observe(model(), d, x10.data()).h_m, 980.0 + 10.0 * 92.6 * std::sin(3.0 * kDeg), 1.0);
}

// The paper's descent (Sec. V) flown as a steady -3 deg glide path at its trim speed.
TEST(AircraftConfig, TrimSteadyDescent) {
  const Data d = make_data(model());
  TrimSpec descent = paper_condition();
  descent.flight_path_deg = -3.0;
  const TrimResult t = trim(model(), d, descent);
  EXPECT_LT(t.residual_norm, 1e-8);
  std::printf("descent trim: alpha %.3f deg, theta %.3f deg, stab %.3f deg, EPR %.4f, iterations %d\n",
              t.alpha_rad / kDeg, t.theta_rad / kDeg, t.u[Control::stabilizer] / kDeg, t.epr, t.iterations);
  EXPECT_NEAR(t.theta_rad - t.alpha_rad, -3.0 * kDeg, 1e-6);
  const TrimResult level_trim = trim(model(), d, paper_condition());
  EXPECT_LT(t.epr, level_trim.epr);  // gravity pulls along the path: less thrust
  EXPECT_GT(t.epr, model().epr_idle);
  // ||x-dot|| over every state but the position and the quaternion (whose rates follow the
  // heading and the flight path) is below the trim tolerance.
  State xdot{};
  ASSERT_EQ(derivatives(model(), d, 0.0, t.x.data(), t.u, Gust{}, xdot.data()), Status::ok);
  double sq = 0;
  for (std::size_t i = kU; i < kNumStates; ++i)
    if (i < kQuatW || i > kQuatZ) sq += xdot[i] * xdot[i];
  EXPECT_LT(std::sqrt(sq), 1e-8);
  EXPECT_NEAR(-xdot[kZDown], -92.6 * std::sin(3.0 * kDeg), 1e-8);
  EXPECT_NEAR(xdot[kXNorth], -92.6 * std::cos(3.0 * kDeg), 1e-8);  // heading 180 deg: south
  // The air thickens by ~0.5 % over the 48 m descended: the path bends slowly off the line.
  const State x10 = rk4(model(), d, t.x, t.u, 0.0, 10.0, 0.01);
  EXPECT_NEAR(observe(model(), d, x10.data()).h_m, 980.0 - 10.0 * 92.6 * std::sin(3.0 * kDeg), 1.0);
}

TEST(AircraftConfig, TrimFailsClearlyBeyondTheEnvelope) {
  const Data d = make_data(model());
  TrimSpec slow = paper_condition();
  slow.V_tas_mps = 45.0;  // far below the flaps-20 stall speed
  EXPECT_THROW(trim(model(), d, slow), TrimError);
}

// A state the aerodynamic tables do not cover is refused at trim, not discovered by the first
// linearisation of the run: V inside the trim's reach but outside the envelope's V range.
TEST(AircraftConfig, TrimRefusesAStateOutsideTheModelsEnvelope) {
  AircraftParams p = params();
  p.aero.envelope.V_max_mps = 90.0;  // the paper's 92.6 m/s trims, but lies beyond
  const Model m = build_model(p);
  const Data d = make_data(m);
  try {
    trim(m, d, paper_condition());
    FAIL() << "trimmed outside the envelope";
  } catch (const TrimError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the model's envelope"), std::string::npos) << e.what();
  }
}

// Parameters within their ranges that make no rigid body are the user's error (ModelError, exit
// 2), named: principal moments 1e5, 1.9e7, 4.4e7 kg m^2 break the triangle inequality.
TEST(AircraftConfig, InertiaThatNoRigidBodyHasIsRejected) {
  AircraftParams p = params();
  p.mass.Izz_kgm2 = 1e5;
  try {
    build_model(p);
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("mass: the inertia tensor is not a rigid body's"), std::string::npos)
        << e.what();
  }
  p = params();
  p.mass.Ixz_kgm2 = 0.0;  // nearly a flat plate in the xy plane: still a body
  p.mass.Izz_kgm2 = 0.999 * (p.mass.Ixx_kgm2 + p.mass.Iyy_kgm2);
  EXPECT_NO_THROW(build_model(p));
}

// Each engine sits on CR-2144's thrust line: 10 ft perpendicular distance below the CG at
// xi = 2.5 deg (b747-data.md §2.3, §9.2).
TEST(AircraftConfig, EnginesLieOnTheCr2144ThrustLine) {
  for (const EngineMount& e : model().engines) {
    const Eigen::Vector3d arm = e.position_b_m.cross(model().thrust_direction_b);
    EXPECT_NEAR(arm.y(), 10.0 * kFt, 0.005);  // nose-up pitching moment per newton of thrust
  }
  EXPECT_NEAR(model().engines[0].position_b_m.y(), -69.4 * kFt, 0.01);
  EXPECT_NEAR(model().engines[2].position_b_m.y(), 39.6 * kFt, 0.01);
}

// Coefficient change per radian of one servo position at the paper's trim.
Coefficients per_rad(Control c) {
  const Data d = make_data(model());
  const TrimResult t = trim(model(), d, paper_condition());
  State x = t.x;
  const double step = 1.0 * kDeg;
  const Coefficients a = coefficients(model(), d, x);
  x[servo_state(c)] += step;
  const Coefficients b = coefficients(model(), d, x);
  return {(b.CL - a.CL) / step, (b.CD - a.CD) / step, (b.CY - a.CY) / step,
          (b.Cl - a.Cl) / step, (b.Cm - a.Cm) / step, (b.Cn - a.Cn) / step};
}

// CR-2144 FC2 stability-axis pair rotated into body axes here, independently of the model.
double body_l(double l, double n) { return std::cos(5.7 * kDeg) * l - std::sin(5.7 * kDeg) * n; }
double body_n(double l, double n) { return std::sin(5.7 * kDeg) * l + std::cos(5.7 * kDeg) * n; }

TEST(AircraftConfig, AileronsRollAndYawWithTheirShare) {
  const double Cl_da = body_l(0.0461, 0.0064), Cn_da = body_n(0.0461, 0.0064);
  const struct { Control c; double sign, share; } cases[] = {
      {Control::right_inner_aileron, -1, 0.28}, {Control::left_inner_aileron, +1, 0.28},
      {Control::right_outer_aileron, -1, 0.72}, {Control::left_outer_aileron, +1, 0.72}};
  for (const auto& k : cases) {
    const Coefficients d = per_rad(k.c);
    // Trailing edge down on the right wing lifts it: left roll (negative).
    EXPECT_NEAR(d.Cl, k.sign * k.share * Cl_da, 1e-6) << name(k.c);
    EXPECT_NEAR(d.Cn, k.sign * k.share * Cn_da, 1e-6) << name(k.c);
    EXPECT_NEAR(d.Cm, 0.0, 1e-9) << name(k.c);
  }
  // Antisymmetric full set = CR-2144's Cl_da per rad of delta_a = left - right.
  const double total = 0.5 * (per_rad(Control::left_inner_aileron).Cl - per_rad(Control::right_inner_aileron).Cl +
                              per_rad(Control::left_outer_aileron).Cl - per_rad(Control::right_outer_aileron).Cl);
  EXPECT_NEAR(total, Cl_da, 1e-6);
}

TEST(AircraftConfig, SpoilersDumpLiftAddDragAndRollTowardsTheirWing) {
  for (std::size_t i = 0; i < 12; ++i) {
    const Control c = static_cast<Control>(index(Control::spoiler_01) + i);
    const Coefficients d = per_rad(c);
    const double y = params().aero.surfaces.spoilers[i].y_m;
    EXPECT_NEAR(d.CL, -0.027, 1e-6) << name(c);
    EXPECT_NEAR(d.CD, 0.004, 1e-6) << name(c);
    EXPECT_NEAR(d.Cl, 0.027 * y / model().span_m, 1e-6) << name(c);  // right panel: right wing down
    EXPECT_GT(d.Cl * y, 0.0) << name(c);
    EXPECT_NEAR(d.Cn, 0.004 * y / model().span_m, 1e-6) << name(c);  // drag yaws towards that wing
  }
}

TEST(AircraftConfig, ElevatorsAndStabilizerPitchAsCr2144) {
  double sum_CL = 0, sum_Cm = 0;
  for (Control c : {Control::right_inner_elevator, Control::left_inner_elevator,
                    Control::right_outer_elevator, Control::left_outer_elevator}) {
    const Coefficients d = per_rad(c);
    const bool inner = c == Control::right_inner_elevator || c == Control::left_inner_elevator;
    const double share = inner ? 0.23 : 0.27;  // 46 : 54 split, halved per side
    EXPECT_NEAR(d.CL, share * 0.338, 1e-6) << name(c);
    EXPECT_NEAR(d.Cm, share * -1.34, 1e-6) << name(c);  // trailing edge down: nose down
    sum_CL += d.CL;
    sum_Cm += d.Cm;
  }
  EXPECT_NEAR(sum_CL, 0.338, 1e-6);
  EXPECT_NEAR(sum_Cm, -1.34, 1e-6);
  const Coefficients s = per_rad(Control::stabilizer);
  EXPECT_NEAR(s.Cm, -1.34 / 0.5, 1e-6);
  EXPECT_NEAR(s.CL, 0.338 / 0.5, 1e-6);
}

TEST(AircraftConfig, RuddersYawLeftForPositiveDeflection) {
  const double Cn_dr = body_n(0.007, -0.109), Cl_dr = body_l(0.007, -0.109);
  const Coefficients u = per_rad(Control::upper_rudder), l = per_rad(Control::lower_rudder);
  EXPECT_NEAR(u.CY + l.CY, 0.175, 1e-6);
  EXPECT_NEAR(u.Cn + l.Cn, Cn_dr, 1e-6);
  EXPECT_LT(u.Cn, 0.0);
  EXPECT_NEAR(u.Cl, 0.6 * Cl_dr, 1e-6);  // the upper rudder, higher, rolls more
  EXPECT_NEAR(l.Cl, 0.4 * Cl_dr, 1e-6);
}

TEST(AircraftConfig, FlapsAndGearAddLiftAndDrag) {
  const Data d = make_data(model());
  const TrimResult t = trim(model(), d, paper_condition());
  const Coefficients base = coefficients(model(), d, t.x);
  State x = t.x;
  x[servo_state(Control::inner_flaps)] = x[servo_state(Control::outer_flaps)] = 30.0 * kDeg;
  const Coefficients flaps30 = coefficients(model(), d, x);
  EXPECT_GT(flaps30.CL - base.CL, 0.3);
  EXPECT_GT(flaps30.CD - base.CD, 0.05);
  x = t.x;
  x[servo_state(Control::landing_gear)] = 1.0;
  EXPECT_NEAR(coefficients(model(), d, x).CD - base.CD, 0.015, 1e-12);
}

TEST(AircraftConfig, OutboardAileronsLockedOutWithFlapsUp) {
  const Data d = make_data(model());
  State x = trim(model(), d, paper_condition()).x;
  const ServoAir air{4775.0, 0.08, 0.0};
  x[servo_state(Control::outer_flaps)] = 0.0;
  EXPECT_EQ(servo_target(model(), d, Control::right_outer_aileron, 0.0, x.data(), 10 * kDeg, air), 0.0);
  EXPECT_NEAR(servo_target(model(), d, Control::right_inner_aileron, 0.0, x.data(), 10 * kDeg, air), 10 * kDeg, 1e-15);
  x[servo_state(Control::outer_flaps)] = 20.0 * kDeg;
  EXPECT_NEAR(servo_target(model(), d, Control::right_outer_aileron, 0.0, x.data(), 10 * kDeg, air), 10 * kDeg, 1e-15);
}

TEST(AircraftConfig, DifferentialThrustYawsAndRolls) {
  const Data d = make_data(model());
  const TrimResult t = trim(model(), d, paper_condition());
  const FlightState fs = observe(model(), d, t.x.data());
  State x = t.x;
  x[servo_state(Control::engine_4)] += 0.1;
  const PropulsionLoads a = propulsion_loads(model(), d, t.x.data(), fs.mach, fs.h_m);
  const PropulsionLoads b = propulsion_loads(model(), d, x.data(), fs.mach, fs.h_m);
  const double dT = b.thrust_N[3] - a.thrust_N[3];
  EXPECT_GT(dT, 1e4);
  const Eigen::Vector3d dM = b.moment_cg_b_Nm - a.moment_cg_b_Nm;
  EXPECT_NEAR(dM.z(), -21.15 * std::cos(2.5 * kDeg) * dT, 1.0);  // right engine: nose left
  EXPECT_NEAR(dM.x(), -21.15 * std::sin(2.5 * kDeg) * dT, 1.0);  // its upward component: left roll
}

// 14 CFR 33.73(b): from flight idle to 95 % of rated takeoff thrust in no more than 5 s
// (b747-data.md §9.4 [S]). Flight idle is the configured idle EPR (idle_thrust_fraction of
// rated). The servo law integrated here is checked against its closed form: rate-limited until
// the lag asks for less than the rate, then exponential with the lag's time constant. The
// configured spool-up takes 4.98 s (docs/aircraft-model.md, Engines): the test holds the time to
// the rule and to what the docs state, so a change to either shows.
TEST(AircraftConfig, EngineSpoolUpFromFlightIdleFollowsTheServoLaw) {
  const Data d = make_data(model());
  const Model& m = model();
  const EngineParams& e = params().engines;
  const auto epr_for = [&](double fraction) {
    return e.epr_idle + (fraction - e.idle_thrust_fraction) / (1 - e.idle_thrust_fraction) * (e.epr_max - e.epr_idle);
  };
  const double epr_95 = epr_for(0.95);
  EXPECT_NEAR(engine_thrust_N(m, epr_95, 0.0, 0.0), 0.95 * e.rated_thrust_N, 1e-6);
  EXPECT_NEAR(engine_thrust_N(m, e.epr_idle, 0.0, 0.0), e.idle_thrust_fraction * e.rated_thrust_N, 1e-6);
  State x{};
  x[servo_state(Control::engine_1)] = e.epr_idle;
  const double dt = 1e-4;
  double t = 0;
  while (x[servo_state(Control::engine_1)] < epr_95 && t < 10) {
    x[servo_state(Control::engine_1)] += dt * servo_rate(m, d, Control::engine_1, t, x.data(), e.epr_max, ServoAir{});
    t += dt;
  }
  const double r = e.epr_rate_up_per_s, tau = e.time_constant_s;
  const double closed_form = (e.epr_max - e.epr_idle - r * tau) / r + tau * std::log(r * tau / (e.epr_max - epr_95));
  std::printf("flight idle -> 95 %% rated thrust in %.3f s (closed form %.3f s)\n", t, closed_form);
  EXPECT_NEAR(t, closed_form, 2e-3);
  EXPECT_LE(t, 5.0);
  EXPECT_NEAR(t, 4.98, 0.01);
}

// The paper's rudder runaway (Sec. V.C): both rudders at 50 deg/s to -25 deg, held there at
// 92.6 m/s, pushed back as the dynamic pressure grows past the blowdown onset.
TEST(AircraftConfig, RudderRunawayReachesTheStopAndBlowsDownWithSpeed) {
  Data d = make_data(model());
  const TrimResult t = trim(model(), d, paper_condition());
  State x = t.x;
  FaultSpec f;
  f.kind = FaultKind::runaway;
  f.controls = {"upper_rudder", "lower_rudder"};
  f.target_deg = -25.0;
  f.rate_deg_s = 50.0;
  activate_fault(model(), d, f, 18.0, x.data());
  const State x_02 = rk4(model(), d, x, t.u, 18.0, 18.2, 0.001);
  EXPECT_NEAR(x_02[servo_state(Control::upper_rudder)], -10.0 * kDeg, 0.05 * kDeg);  // 50 deg/s
  const State x_1 = rk4(model(), d, x_02, t.u, 18.2, 19.0, 0.001);
  EXPECT_NEAR(x_1[servo_state(Control::lower_rudder)], -25.0 * kDeg, 0.1 * kDeg);
  EXPECT_GT(observe(model(), d, x_1.data()).r_radps, 0.0);  // negative rudder: nose right

  const double qbar_fast = 0.5 * 1.1138 * 110.0 * 110.0;  // 110 m/s at 980 m
  const ServoAir fast{qbar_fast, 0.0, 0.0};
  const double limit = 25.0 * kDeg * 5065.0 / qbar_fast;
  EXPECT_NEAR(servo_target(model(), d, Control::upper_rudder, 19.0, x_1.data(), 0.0, fast), -limit, 1e-12);
  EXPECT_GT(servo_rate(model(), d, Control::upper_rudder, 19.0, x_1.data(), 0.0, fast), 0.0);
}

// El Al 1862: both right engines leave; thrust, mass, CG, inertia and the right wing change.
TEST(AircraftConfig, RightEnginesSeparate) {
  Data d = make_data(model());
  const TrimResult t = trim(model(), d, paper_condition());
  State x = t.x;
  FaultSpec f;
  f.kind = FaultKind::engine_separation;
  f.controls = {"engine_3", "engine_4"};
  activate_fault(model(), d, f, 18.0, x.data());
  EXPECT_NEAR(d.mass.mass_kg, 255841.0 - 10000.0, 1e-6);
  EXPECT_NEAR(d.mass.cg_b_m.y(), -5000.0 * (12.07 + 21.15) / 245841.0, 1e-9);
  EXPECT_NEAR(d.mass.cg_b_m.x(), -5000.0 * (8.41 - 0.74) / 245841.0, 1e-9);
  const FlightState fs = observe(model(), d, x.data());
  EXPECT_EQ(fs.thrust_N[2], 0.0);
  EXPECT_EQ(fs.thrust_N[3], 0.0);
  EXPECT_GT(fs.thrust_N[0], 1e4);
  State xdot{};
  derivatives(model(), d, 18.0, x.data(), t.u, Gust{}, xdot.data());
  EXPECT_GT(xdot[kR], 0.0);  // the left engines yaw the nose right
  EXPECT_THROW(activate_fault(model(), d, f, 19.0, x.data()), std::invalid_argument);
  // Still trimmable on two engines with aileron and rudder, at higher EPR.
  TrimSpec spec = paper_condition();
  spec.lateral = LateralTrim::wings_level;
  const TrimResult t2 = trim(model(), d, spec);
  std::printf("two engines out: EPR %.3f, aileron %.2f deg, rudder %.2f deg, beta %.2f deg\n", t2.epr,
              0.5 * (t2.u[Control::left_inner_aileron] - t2.u[Control::right_inner_aileron]) / kDeg,
              t2.u[Control::upper_rudder] / kDeg, t2.beta_rad / kDeg);
  EXPECT_GT(t2.epr, t.epr);
}

TEST(AircraftConfig, DerivativesReportBadInputsInsteadOfThrowing) {
  const Data d = make_data(model());
  const TrimResult t = trim(model(), d, paper_condition());
  State xdot{};
  State x = t.x;
  x[kQ] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(derivatives(model(), d, 0.0, x.data(), t.u, Gust{}, xdot.data()), Status::non_finite_input);
  for (double v : xdot) EXPECT_EQ(v, 0.0);
  Commands u = t.u;
  u[Control::engine_2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(derivatives(model(), d, 0.0, t.x.data(), u, Gust{}, xdot.data()), Status::non_finite_input);
  x = t.x;
  x[kW] = x[kU];  // alpha 45 deg
  EXPECT_EQ(derivatives(model(), d, 0.0, x.data(), t.u, Gust{}, xdot.data()), Status::out_of_envelope);
  for (double v : xdot) EXPECT_TRUE(std::isfinite(v));
  x = t.x;
  for (std::size_t i = kQuatW; i <= kQuatZ; ++i) x[i] = 0.0;
  EXPECT_EQ(derivatives(model(), d, 0.0, x.data(), t.u, Gust{}, xdot.data()), Status::non_finite_input);
  x = t.x;
  x[kU] = x[kW] = 0.0;
  x[kV] = 90.0;  // air straight from abeam: alpha-rate undefined, still finite derivatives
  EXPECT_EQ(derivatives(model(), d, 0.0, x.data(), t.u, Gust{}, xdot.data()), Status::out_of_envelope);
  for (double v : xdot) EXPECT_TRUE(std::isfinite(v));
  Gust g;
  g.velocity_b_mps = Eigen::Vector3d(0, 0, -60);  // a 60 m/s updraft (z down): alpha 36 deg
  EXPECT_EQ(derivatives(model(), d, 0.0, t.x.data(), t.u, g, xdot.data()), Status::out_of_envelope);
}

// A head-on gust of the same speed as a body velocity change gives the same aerodynamics: the
// plant sees only the air-relative velocity.
TEST(AircraftConfig, GustActsThroughTheAirRelativeVelocity) {
  const Data d = make_data(model());
  const TrimResult t = trim(model(), d, paper_condition());
  Gust g;
  g.velocity_b_mps = Eigen::Vector3d(-3.0, 1.0, -2.0);
  State x = t.x;
  x[kU] -= g.velocity_b_mps.x();
  x[kV] -= g.velocity_b_mps.y();
  x[kW] -= g.velocity_b_mps.z();
  const FlightState a = observe(model(), d, t.x.data(), g), b = observe(model(), d, x.data());
  EXPECT_NEAR(a.alpha_rad, b.alpha_rad, 1e-15);
  EXPECT_NEAR(a.beta_rad, b.beta_rad, 1e-15);
  EXPECT_NEAR(a.V_tas_mps, b.V_tas_mps, 1e-12);
  EXPECT_GT(a.alpha_rad, t.alpha_rad);  // air moving up (negative z) raises alpha
}

TEST(AircraftConfig, PaperConditionModesAreNamedAndStable) {
  const Data d = make_data(model());
  const TrimResult t = trim(model(), d, paper_condition());
  const LinearModel lin = linearize(model(), d, t.x, t.u);
  EXPECT_EQ(lin.A.rows(), static_cast<Eigen::Index>(kNumLinearStates));
  EXPECT_EQ(lin.B.cols(), static_cast<Eigen::Index>(kNumControls));
  EXPECT_EQ(lin.C.rows(), static_cast<Eigen::Index>(kNumOutputs));
  EXPECT_LT(lin.max_step_disagreement, 1e-4);
  // C picks the Table 2 outputs: theta from theta, h from h, psi from psi despite 180 deg.
  EXPECT_NEAR(lin.C(1, 7), 1.0, 1e-6);
  EXPECT_NEAR(lin.C(2, 8), 1.0, 1e-6);
  EXPECT_NEAR(lin.C(6, 11), 1.0, 1e-6);
  for (const Mode& m : rigid_body_modes(lin)) {
    std::printf("paper condition %-12s lambda %9.5f %+9.5fi  wn %.4f  zeta %.4f  tau %.2f s\n", mode_name(m.kind),
                m.eigenvalue.real(), m.eigenvalue.imag(), m.wn_radps, m.zeta, m.time_constant_s);
    EXPECT_NE(m.kind, ModeKind::other);
    if (m.kind != ModeKind::spiral) {
      EXPECT_LT(m.eigenvalue.real(), 0.0) << mode_name(m.kind);
    }
  }
}

// Scenario files describe faults and trims through the same reader.
TEST(AircraftConfig, FaultAndTrimSpecsReadFromYaml) {
  const FaultSpec f = app::decode<FaultSpec>(
      app::parse_document("kind: runaway\ncontrols: [upper_rudder, lower_rudder]\ntarget_deg: -25\nrate_deg_s: 50\n",
                          "fault.yaml"),
      "fault.yaml");
  EXPECT_EQ(f.kind, FaultKind::runaway);
  EXPECT_EQ(f.controls, (std::vector<std::string>{"upper_rudder", "lower_rudder"}));
  EXPECT_EQ(f.target_deg, -25.0);
  EXPECT_EQ(f.rate_deg_s, 50.0);
  const FaultSpec lock = app::decode<FaultSpec>(
      app::parse_document("kind: lock_in_place\ncontrols: [right_inner_elevator]\nposition_deg: 2.33\n", "lock.yaml"),
      "lock.yaml");
  EXPECT_EQ(lock.position_deg, 2.33);
  EXPECT_TRUE(std::isnan(app::decode<FaultSpec>(app::parse_document("kind: float\ncontrols: [stabilizer]\n", "f.yaml"),
                                                "f.yaml")
                             .position_deg));
  EXPECT_THROW(app::decode<FaultSpec>(app::parse_document("kind: runaway\ncontrols: [upper_rudder]\n", "bad.yaml"),
                                      "bad.yaml"),
               app::ConfigError);  // a runaway needs its rate
  const TrimSpec t = app::decode<TrimSpec>(
      app::parse_document("h_m: 980\nV_tas_mps: 92.6\nheading_deg: 180\nflap_deg: 20\ngear_down: false\n"
                          "turn_rate_deg_s: 1.5\nlateral: wings_level\n",
                          "trim.yaml"),
      "trim.yaml");
  EXPECT_EQ(t.turn_rate_deg_s, 1.5);
  EXPECT_EQ(t.lateral, LateralTrim::wings_level);
  EXPECT_EQ(t.pitch_surface, PitchTrimSurface::stabilizer);
}

// The linearised nonlinear model against CR-2144's dimensional derivatives at FC2, body axes
// (Table IX-4 and the primed Table IX-8, b747-data.md §4 [S]), in the state-space form with the
// w-dot terms moved to the left: dw'/dw = Z_w / (1 - Z_wdot) etc.
TEST(AircraftConfig, Fc2LinearisationReproducesTableIX4AndIX8) {
  const Data d = make_data(model());
  const TrimResult t = trim(model(), d, level(0.0, 278.0 * kFt, 20.0, false));
  const LinearModel lin = linearize(model(), d, t.x, t.u);
  const auto A = [&](Eigen::Index row, Control c) { return lin.A(row, static_cast<Eigen::Index>(kNumRigidStates + index(c))); };
  const Eigen::Index v = 1, w = 2, p = 3, q = 4, r = 5;
  const double V = 278.0 * kFt, U0 = 278.0 * std::cos(5.7 * kDeg);  // ft/s for the table side
  const double Zwd = 0.0338, Mwd = -0.000240, Zw = -0.613, Mw = -0.00193, Mq = -0.437, Zq = -7.58;
  const double Zde = -9.73, Mde = -0.574;
  const double elevator_w = A(w, Control::right_inner_elevator) + A(w, Control::left_inner_elevator) +
                            A(w, Control::right_outer_elevator) + A(w, Control::left_outer_elevator);
  const double elevator_q = A(q, Control::right_inner_elevator) + A(q, Control::left_inner_elevator) +
                            A(q, Control::right_outer_elevator) + A(q, Control::left_outer_elevator);
  const auto aileron = [&](Eigen::Index row) {  // per rad of delta_a = left - right
    return 0.5 * (A(row, Control::left_inner_aileron) + A(row, Control::left_outer_aileron) -
                  A(row, Control::right_inner_aileron) - A(row, Control::right_outer_aileron));
  };
  struct Row { const char* what; double model, table; };
  const Row rows[] = {
      {"Z_w/(1-Z_wd)", lin.A(w, w), Zw / (1 - Zwd)},
      {"M_w + M_wd Z_w'", lin.A(q, w) * kFt, Mw + Mwd * Zw / (1 - Zwd)},
      {"M_q + M_wd (Z_q+U0)'", lin.A(q, q), Mq + Mwd * (Zq + U0) / (1 - Zwd)},
      {"Z_de'", elevator_w / kFt, Zde / (1 - Zwd)},
      {"M_de'", elevator_q, Mde + Mwd * Zde / (1 - Zwd)},
      {"L'_beta", lin.A(p, v) * V, -1.63},
      {"N'_beta", lin.A(r, v) * V, 0.247},
      {"L'_p", lin.A(p, p), -1.10},
      {"N'_p", lin.A(r, p), -0.125},
      {"L'_r", lin.A(p, r), 0.198},
      {"N'_r", lin.A(r, r), -0.229},
      {"L'_da", aileron(p), 0.318},
      {"N'_da", aileron(r), 0.0300},
      {"L'_dr", A(p, Control::upper_rudder) + A(p, Control::lower_rudder), 0.110},
      {"N'_dr", A(r, Control::upper_rudder) + A(r, Control::lower_rudder), -0.233},
      {"Y_v", lin.A(v, v), -0.0997},
  };
  for (const Row& row : rows) {
    std::printf("%-22s model %10.5f  CR-2144 %10.5f  (%+.1f %%)\n", row.what, row.model, row.table,
                100 * (row.model / row.table - 1));
    EXPECT_NEAR(row.model, row.table, 0.02 * std::fabs(row.table)) << row.what;
  }
}

}  // namespace
}  // namespace b747::aircraft
