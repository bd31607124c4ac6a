#include "aircraft/plant.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "aircraft/aerodynamics.h"
#include "aircraft/atmosphere.h"
#include "aircraft/propulsion.h"
#include "aircraft/rigid_body.h"
#include "aircraft/servos.h"

namespace b747::aircraft {
namespace {

bool finite(const double* v, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

struct Kinematics {
  Eigen::Vector4d q;           // unit quaternion
  Eigen::Matrix3d R;           // body to NED
  Eigen::Vector3d v_b, omega_b;
  AirData air;
  double h_m = 0;
  AirState atm;
};

Kinematics kinematics(const double* x, const Gust& gust) {
  Kinematics k;
  const Eigen::Vector4d q_raw = quaternion_of(x);
  k.q = q_raw / q_raw.norm();
  k.R = rotation_body_to_ned(k.q);
  k.v_b = Eigen::Vector3d(x[kU], x[kV], x[kW]);
  k.omega_b = Eigen::Vector3d(x[kP], x[kQ], x[kR]);
  k.h_m = -x[kZDown];
  k.atm = isa(k.h_m);
  const Eigen::Vector3d v_air = k.v_b - gust.velocity_b_mps;
  const double V = v_air.norm();
  k.air.V_mps = V;
  k.air.alpha_rad = std::atan2(v_air.z(), v_air.x());
  k.air.beta_rad = V > 0.0 ? std::asin(std::clamp(v_air.y() / V, -1.0, 1.0)) : 0.0;
  k.air.mach = V / k.atm.speed_of_sound_mps;
  k.air.qbar_Pa = 0.5 * k.atm.density_kgpm3 * V * V;
  k.air.rates_b_radps = k.omega_b - gust.rates_b_radps;
  return k;
}

}  // namespace

Data make_data(const Model& model) {
  Data d;
  d.mass = model.nominal_mass;
  for (double& e : d.effectiveness.values) e = 1.0;
  return d;
}

const char* describe(Status s) noexcept {
  switch (s) {
    case Status::ok: return "ok";
    case Status::non_finite_input: return "non-finite state, command or gust";
    case Status::out_of_envelope: return "outside the aerodynamic model's envelope (alpha, beta, V or h)";
  }
  return "unknown status";
}

Status derivatives(const Model& m, const Data& d, double t_s, const double* x, const Commands& u,
                   const Gust& gust, double* xdot) noexcept {
  if (!finite(x, kNumStates) || !finite(u.values.data(), kNumControls) ||
      !finite(gust.velocity_b_mps.data(), 3) || !finite(gust.rates_b_radps.data(), 3) ||
      !std::isfinite(t_s) || !(quaternion_of(x).squaredNorm() > 0.0)) {
    for (std::size_t i = 0; i < kNumStates; ++i) xdot[i] = 0.0;
    return Status::non_finite_input;
  }
  const Kinematics k = kinematics(x, gust);
  if (!(k.air.V_mps > 1.0)) {
    for (std::size_t i = 0; i < kNumStates; ++i) xdot[i] = 0.0;
    return Status::out_of_envelope;
  }
  const AeroLoads aero = aerodynamic_loads(m, d, k.air, x);
  const PropulsionLoads prop = propulsion_loads(m, d, x, k.air.mach, k.h_m);

  // Forces and moments about the CG without the alpha-rate terms.
  const double mass = d.mass.mass_kg;
  const Eigen::Vector3d arm_ref = -d.mass.cg_b_m;  // aerodynamic reference point from the CG
  const Eigen::Vector3d F0 = aero.force_b_N + prop.force_b_N;
  const Eigen::Vector3d M0 = aero.moment_b_Nm + arm_ref.cross(aero.force_b_N) + prop.moment_cg_b_Nm;
  const Eigen::Vector3d a0 = body_acceleration(d.mass, k.R, k.v_b, k.omega_b, F0);

  // Alpha-dot depends on u-dot and w-dot, which depend on the alpha-dot lift: solve exactly
  // (the gust is held over the tick, so the air-relative velocity changes as the body's).
  const Eigen::Vector3d v_air = k.v_b - gust.velocity_b_mps;
  const double Vxz2 = v_air.x() * v_air.x() + v_air.z() * v_air.z();
  const Eigen::Vector3d& Fa = aero.force_per_alphadot;
  double alphadot = 0.0;  // undefined when the air comes from straight abeam
  if (Vxz2 > 1e-6) {
    const double alphadot0 = (v_air.x() * a0.z() - v_air.z() * a0.x()) / Vxz2;
    const double loop = (v_air.x() * Fa.z() - v_air.z() * Fa.x()) / (mass * Vxz2);
    alphadot = alphadot0 / (1.0 - loop);
  }
  const Eigen::Vector3d F = F0 + alphadot * Fa;
  const Eigen::Vector3d M = M0 + alphadot * (aero.moment_per_alphadot + arm_ref.cross(Fa));
  rigid_body_derivatives(d.mass, x, F, M, xdot);

  const ServoAir servo_air{k.air.qbar_Pa, k.air.alpha_rad, k.air.beta_rad};
  for (Control c : all_controls()) xdot[servo_state(c)] = servo_rate(m, d, c, t_s, x, u[c], servo_air);

  const bool inside = k.air.alpha_rad >= m.alpha_min_rad && k.air.alpha_rad <= m.alpha_max_rad &&
                      std::fabs(k.air.beta_rad) <= m.beta_max_rad && k.air.V_mps >= m.V_min_mps &&
                      k.air.V_mps <= m.V_max_mps && k.h_m >= kIsaMinAltitude_m && k.h_m <= kIsaMaxAltitude_m;
  return inside ? Status::ok : Status::out_of_envelope;
}

FlightState observe(const Model& m, const Data& d, const double* x, const Gust& gust) noexcept {
  const Kinematics k = kinematics(x, gust);
  FlightState s;
  s.h_m = k.h_m;
  s.V_tas_mps = k.air.V_mps;
  s.alpha_rad = k.air.alpha_rad;
  s.beta_rad = k.air.beta_rad;
  s.mach = k.air.mach;
  s.qbar_Pa = k.air.qbar_Pa;
  const EulerAngles e = euler_from_quaternion(k.q);
  s.phi_rad = e.phi_rad;
  s.theta_rad = e.theta_rad;
  s.psi_rad = e.psi_rad;
  s.p_radps = x[kP];
  s.q_radps = x[kQ];
  s.r_radps = x[kR];
  s.x_north_m = x[kXNorth];
  s.y_east_m = x[kYEast];
  for (Control c : all_controls()) s.positions[c] = x[servo_state(c)];
  const PropulsionLoads prop = propulsion_loads(m, d, x, k.air.mach, k.h_m);
  for (std::size_t i = 0; i < kNumEngines; ++i) {
    s.epr[i] = x[servo_state(static_cast<Control>(index(Control::engine_1) + i))];
    s.thrust_N[i] = prop.thrust_N[i];
  }
  return s;
}

Outputs true_outputs(const FlightState& s) noexcept {
  Outputs y;
  y[Output::phi] = s.phi_rad;
  y[Output::theta] = s.theta_rad;
  y[Output::psi] = s.psi_rad;
  y[Output::V_tas] = s.V_tas_mps;
  y[Output::alpha] = s.alpha_rad;
  y[Output::beta] = s.beta_rad;
  y[Output::h] = s.h_m;
  return y;
}

}  // namespace b747::aircraft
