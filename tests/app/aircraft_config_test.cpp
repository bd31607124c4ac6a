// The plant built from config/b747_100_200.yaml (read by the strict app reader) against the
// published data: CR-2144 FC1/FC2 modes from the linearised nonlinear model, the trim at the
// paper's condition, the signs of every surface, and the consistency of the thrust line.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "aircraft/aerodynamics.h"
#include "aircraft/aircraft_params.h"
#include "aircraft/linearize.h"
#include "aircraft/model.h"
#include "aircraft/plant.h"
#include "aircraft/trim.h"
#include "app/config_reader.h"

namespace b747::aircraft {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFt = 0.3048;

const AircraftParams& params() {
  static const AircraftParams p =
      app::load_config<AircraftParams>(std::string(B747SIM_SOURCE_DIR) + "/config/b747_100_200.yaml");
  return p;
}

const Model& model() {
  static const Model m = build_model(params());
  return m;
}

TrimSpec level(double h_m, double V_mps, double flap_deg, bool gear_down) {
  TrimSpec s;
  s.h_m = h_m;
  s.V_tas_mps = V_mps;
  s.flap_deg = flap_deg;
  s.gear_down = gear_down;
  return s;
}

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

// Classic RK4 with the commands and gust held, as the app holds them over a tick.
State rk4(const Model& m, const Data& d, State x, const Commands& u, double t0, double t1, double dt) {
  const auto f = [&](double t, const State& s) {
    State k{};
    EXPECT_EQ(derivatives(m, d, t, s.data(), u, Gust{}, k.data()), Status::ok);
    return k;
  };
  const auto axpy = [](const State& a, double h, const State& k) {
    State r;
    for (std::size_t i = 0; i < kNumStates; ++i) r[i] = a[i] + h * k[i];
    return r;
  };
  const long steps = std::lround((t1 - t0) / dt);
  for (long n = 0; n < steps; ++n) {
    const double t = t0 + static_cast<double>(n) * dt;
    const State k1 = f(t, x), k2 = f(t + dt / 2, axpy(x, dt / 2, k1));
    const State k3 = f(t + dt / 2, axpy(x, dt / 2, k2)), k4 = f(t + dt, axpy(x, dt, k3));
    for (std::size_t i = 0; i < kNumStates; ++i) x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return x;
}

TrimSpec paper_condition() {
  TrimSpec s = level(980.0, 92.6, 20.0, false);
  s.heading_deg = 180.0;
  return s;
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

TEST(AircraftConfig, TrimFailsClearlyBeyondTheEnvelope) {
  const Data d = make_data(model());
  TrimSpec slow = paper_condition();
  slow.V_tas_mps = 45.0;  // far below the flaps-20 stall speed
  EXPECT_THROW(trim(model(), d, slow), TrimError);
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

}  // namespace
}  // namespace b747::aircraft
