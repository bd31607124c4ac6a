#include "aircraft/model.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace b747::aircraft {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void require(bool ok, const std::string& what) {
  if (!ok) throw ModelError("aircraft model: " + what);
}

// The stall shape needs the linear lift line to pass above CL_max at the stall angle, and its
// rounding to start above the trim point, or the published derivatives would not hold at trim.
void check_stall_shape(const AeroSet& s, const std::string& which) {
  const double x_peak = s[Aero::CL_ref] + s[Aero::CL_alpha] * (s[Aero::alpha_stall] - s[Aero::alpha_ref]);
  const double x_break = 2.0 * s[Aero::CL_max] - x_peak;
  require(x_peak > s[Aero::CL_max], which + ": CL_max is not reached below alpha_stall_deg");
  require(x_break > s[Aero::CL_ref], which + ": stall rounding would start below the trim CL");
}

Servo surface_servo(const SurfaceServoParams& p) {
  Servo s;
  s.min = p.min_deg * kDeg;
  s.max = p.max_deg * kDeg;
  s.rate_up = s.rate_down = p.rate_deg_s * kDeg;
  s.time_constant_s = p.time_constant_s;
  s.blowdown_onset_qbar_Pa = p.blowdown_onset_qbar_Pa;
  s.float_flow = p.float_flow;
  s.float_gain = p.float_gain;
  return s;
}

}  // namespace

AeroSet body_axis_aero_set(const AeroPointParams& p, double tau) {
  AeroSet s;
  const double a0 = p.alpha_ref_deg * kDeg;
  s[Aero::alpha_ref] = a0;
  s[Aero::mach_ref] = p.mach_ref;
  s[Aero::stabilizer_ref] = p.stabilizer_ref_deg * kDeg;
  s[Aero::CL_ref] = p.CL;
  // Drag polar CD = CD0 + k CL_wing^2 through the published CD and CD_alpha at the trim point.
  s[Aero::k_polar] = p.CD_alpha / (2.0 * p.CL * p.CL_alpha);
  s[Aero::CD0] = p.CD - s[Aero::k_polar] * p.CL * p.CL;
  s[Aero::Cm_ref] = p.Cm;
  s[Aero::CL_alpha] = p.CL_alpha;
  s[Aero::CL_alphadot] = p.CL_alphadot;
  s[Aero::CL_q] = p.CL_q;
  s[Aero::CL_M] = p.CL_M;
  s[Aero::CL_de] = p.CL_de;
  s[Aero::CL_ds] = p.CL_de / tau;
  s[Aero::Cm_alpha] = p.Cm_alpha;
  s[Aero::Cm_alphadot] = p.Cm_alphadot;
  s[Aero::Cm_q] = p.Cm_q;
  s[Aero::Cm_M] = p.Cm_M;
  s[Aero::Cm_de] = p.Cm_de;
  s[Aero::Cm_ds] = p.Cm_de / tau;
  s[Aero::CL_max] = p.CL_max;
  s[Aero::alpha_stall] = p.alpha_stall_deg * kDeg;
  s[Aero::post_stall_fraction] = p.post_stall_CL_fraction;

  // Stability axes at alpha_ref -> body axes: [l; n]_b = R^T [l; n]_s, [p; r]_s = R [p; r]_b.
  const double c = std::cos(a0), sn = std::sin(a0);
  Eigen::Matrix2d R;
  R << c, sn, -sn, c;
  const auto to_body = [&](double l, double n) { return Eigen::Vector2d(R.transpose() * Eigen::Vector2d(l, n)); };
  const Eigen::Vector2d beta = to_body(p.Cl_beta, p.Cn_beta);
  const Eigen::Vector2d da = to_body(p.Cl_da, p.Cn_da);
  const Eigen::Vector2d dr = to_body(p.Cl_dr, p.Cn_dr);
  Eigen::Matrix2d rates_s;
  rates_s << p.Cl_p, p.Cl_r, p.Cn_p, p.Cn_r;
  const Eigen::Matrix2d rates_b = R.transpose() * rates_s * R;
  s[Aero::CY_beta] = p.CY_beta;
  s[Aero::Cl_beta] = beta(0);
  s[Aero::Cn_beta] = beta(1);
  s[Aero::Cl_p] = rates_b(0, 0);
  s[Aero::Cl_r] = rates_b(0, 1);
  s[Aero::Cn_p] = rates_b(1, 0);
  s[Aero::Cn_r] = rates_b(1, 1);
  s[Aero::Cl_da] = da(0);
  s[Aero::Cn_da] = da(1);
  s[Aero::CY_dr] = p.CY_dr;
  s[Aero::Cl_dr] = dr(0);
  s[Aero::Cn_dr] = dr(1);
  return s;
}

Model build_model(const AircraftParams& p) {
  Model m;
  m.wing_area_m2 = p.geometry.wing_area_m2;
  m.span_m = p.geometry.span_m;
  m.mac_m = p.geometry.mac_m;
  m.nominal_mass = mass_properties(p.mass);
  // A rigid body's principal moments are positive and each is at most the sum of the other two.
  const Eigen::Vector3d principal =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m.nominal_mass.inertia_kgm2, Eigen::EigenvaluesOnly).eigenvalues();
  require(principal(0) > 0.0 && principal(2) <= principal(0) + principal(1),
          "mass: the inertia tensor is not a rigid body's (principal moments positive, each at most the sum of the "
          "other two)");

  const SurfaceEffectParams& se = p.aero.surfaces;
  m.approach = body_axis_aero_set(p.aero.approach, se.stabilizer_elevator_tau);
  m.landing = body_axis_aero_set(p.aero.landing, se.stabilizer_elevator_tau);
  // CR-2144 FC1 includes the gear; the flap blend carries the rest, so take the gear out here.
  m.landing[Aero::CD0] -= se.gear_CD;
  check_stall_shape(m.approach, "aero.approach");
  check_stall_shape(m.landing, "aero.landing");
  m.flap_approach_rad = p.aero.approach.flap_deg * kDeg;
  m.flap_landing_rad = p.aero.landing.flap_deg * kDeg;
  require(m.flap_landing_rad > m.flap_approach_rad, "aero.landing.flap_deg must exceed approach");
  m.gear_CD = se.gear_CD;

  m.aileron_inboard_share = se.aileron_inboard_share;
  m.aileron_lockout_full_flap_rad = se.aileron_lockout_full_flap_deg * kDeg;
  m.elevator_inboard_share = se.elevator_inboard_share;
  m.elevator_inboard_y_m = se.elevator_inboard_y_m;
  m.elevator_outboard_y_m = se.elevator_outboard_y_m;
  m.rudder_upper_force_share = se.rudder_upper_force_share;
  m.rudder_upper_roll_share = se.rudder_upper_roll_share;
  require(se.spoilers.size() == m.spoilers.size(), "aero.surfaces.spoilers needs 12 panels");
  for (std::size_t i = 0; i < m.spoilers.size(); ++i)
    m.spoilers[i] = {se.spoilers[i].y_m, se.spoilers[i].CL_per_rad, se.spoilers[i].CD_per_rad};

  const EnvelopeParams& env = p.aero.envelope;
  m.alpha_min_rad = env.alpha_min_deg * kDeg;
  m.alpha_max_rad = env.alpha_max_deg * kDeg;
  m.beta_max_rad = env.beta_max_deg * kDeg;
  m.V_min_mps = env.V_min_mps;
  m.V_max_mps = env.V_max_mps;

  const EngineParams& e = p.engines;
  require(e.epr_max > e.epr_idle, "engines.epr_max must exceed epr_idle");
  require(e.mounts.size() == kNumEngines, "engines.mounts needs 4 engines");
  require(e.lapse.size() == e.lapse_mach.size() * e.lapse_altitude_m.size() &&
              e.lapse_mach.size() >= 2 && e.lapse_altitude_m.size() >= 2,
          "engines.lapse table shape");
  m.rated_thrust_N = e.rated_thrust_N;
  m.idle_thrust_fraction = e.idle_thrust_fraction;
  m.epr_idle = e.epr_idle;
  m.epr_max = e.epr_max;
  const double xi = e.thrust_inclination_deg * kDeg;
  m.thrust_direction_b = Eigen::Vector3d(std::cos(xi), 0.0, -std::sin(xi));
  m.lapse_mach = e.lapse_mach;
  m.lapse_altitude_m = e.lapse_altitude_m;
  m.lapse = e.lapse;
  for (std::size_t i = 0; i < kNumEngines; ++i) {
    const EngineMountParams& mp = e.mounts[i];
    m.engines[i] = {Eigen::Vector3d(mp.position_b_m[0], mp.position_b_m[1], mp.position_b_m[2]),
                    mp.mass_kg, mp.separation_CL, mp.separation_CD};
  }

  for (Control c : all_controls()) {
    if (is_surface(c)) {
      const SurfaceServoParams& sp = p.servos.servo[c];
      require(sp.max_deg > sp.min_deg, "servos." + std::string(name(c)) + ": max_deg <= min_deg");
      m.servos[c] = surface_servo(sp);
    } else if (is_engine(c)) {
      Servo& s = m.servos[c];
      s.min = e.epr_idle;
      s.max = e.epr_max;
      s.rate_up = e.epr_rate_up_per_s;
      s.rate_down = e.epr_rate_down_per_s;
      s.time_constant_s = e.time_constant_s;
    } else {
      Servo& s = m.servos[c];
      s.min = 0.0;
      s.max = 1.0;
      s.rate_up = s.rate_down = p.gear.rate_per_s;
      s.time_constant_s = p.gear.time_constant_s;
    }
  }
  return m;
}

}  // namespace b747::aircraft
