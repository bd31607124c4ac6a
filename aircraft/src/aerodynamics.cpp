#include "aircraft/aerodynamics.h"

#include <algorithm>
#include <cmath>

namespace b747::aircraft {
namespace {

double pos(const double* x, Control c) { return x[servo_state(c)]; }

// Coefficient increments of the surfaces, stability-axis lift/drag and body-axis moments.
struct Increment {
  double CL = 0, CD = 0, CY = 0, Cl = 0, Cm = 0, Cn = 0;
};

// Lift and drag at spanwise station y roll and yaw the aircraft (right wing y > 0).
void add_wing_station(Increment& inc, double dCL, double dCD, double y_over_b) {
  inc.CL += dCL;
  inc.CD += dCD;
  inc.Cl -= dCL * y_over_b;
  inc.Cn += dCD * y_over_b;
}

Increment surface_increments(const Model& m, const Data& d, const AeroSet& s, const double* x) {
  Increment inc;
  const auto eff = [&](Control c) { return d.effectiveness[c]; };
  const double b = m.span_m;

  // Ailerons (trailing edge down positive): CR-2144's delta_a = left - right, shared inboard /
  // outboard; the outboard pair's lockout acts on its servo command.
  const double in = m.aileron_inboard_share, out = 1.0 - m.aileron_inboard_share;
  const double da = in * (eff(Control::left_inner_aileron) * pos(x, Control::left_inner_aileron) -
                          eff(Control::right_inner_aileron) * pos(x, Control::right_inner_aileron)) +
                    out * (eff(Control::left_outer_aileron) * pos(x, Control::left_outer_aileron) -
                           eff(Control::right_outer_aileron) * pos(x, Control::right_outer_aileron));
  inc.Cl += s[Aero::Cl_da] * da;
  inc.Cn += s[Aero::Cn_da] * da;

  // Spoiler panels #1..#12: lift dump and drag at their stations.
  for (std::size_t i = 0; i < m.spoilers.size(); ++i) {
    const Control c = static_cast<Control>(index(Control::spoiler_01) + i);
    const double delta = eff(c) * pos(x, c);
    add_wing_station(inc, m.spoilers[i].CL_per_rad * delta, m.spoilers[i].CD_per_rad * delta,
                     m.spoilers[i].y_m / b);
  }

  // Elevators: shares of the total; left/right asymmetry rolls through the panel's lift.
  const double e_in = 0.5 * m.elevator_inboard_share, e_out = 0.5 * (1.0 - m.elevator_inboard_share);
  const struct { Control c; double share; double y_m; } elevators[] = {
      {Control::right_inner_elevator, e_in, m.elevator_inboard_y_m},
      {Control::left_inner_elevator, e_in, -m.elevator_inboard_y_m},
      {Control::right_outer_elevator, e_out, m.elevator_outboard_y_m},
      {Control::left_outer_elevator, e_out, -m.elevator_outboard_y_m},
  };
  for (const auto& el : elevators) {
    const double delta = el.share * eff(el.c) * pos(x, el.c);
    inc.CL += s[Aero::CL_de] * delta;
    inc.Cm += s[Aero::Cm_de] * delta;
    inc.Cl -= s[Aero::CL_de] * delta * el.y_m / b;
  }

  // Stabiliser about its trim reference of the published condition.
  const double ds = eff(Control::stabilizer) * pos(x, Control::stabilizer) - s[Aero::stabilizer_ref];
  inc.CL += s[Aero::CL_ds] * ds;
  inc.Cm += s[Aero::Cm_ds] * ds;

  // Rudders (trailing edge left positive, CR-2144): shares of the total derivatives.
  const double up_f = m.rudder_upper_force_share, up_l = m.rudder_upper_roll_share;
  const double dr_u = eff(Control::upper_rudder) * pos(x, Control::upper_rudder);
  const double dr_l = eff(Control::lower_rudder) * pos(x, Control::lower_rudder);
  const double dr_force = up_f * dr_u + (1.0 - up_f) * dr_l;
  inc.CY += s[Aero::CY_dr] * dr_force;
  inc.Cn += s[Aero::Cn_dr] * dr_force;
  inc.Cl += s[Aero::Cl_dr] * (up_l * dr_u + (1.0 - up_l) * dr_l);

  // Gear drag; the wing station of a separated engine loses lift and gains drag.
  inc.CD += m.gear_CD * pos(x, Control::landing_gear);
  for (std::size_t i = 0; i < kNumEngines; ++i)
    if (d.engine_separated[i])
      add_wing_station(inc, m.engines[i].separation_CL, m.engines[i].separation_CD,
                       m.engines[i].position_b_m.y() / b);
  return inc;
}

}  // namespace

AeroSet blended_aero_set(const Model& m, double flap_rad) noexcept {
  const double f = std::clamp((flap_rad - m.flap_approach_rad) / (m.flap_landing_rad - m.flap_approach_rad),
                              0.0, 1.0);
  AeroSet s;
  for (std::size_t i = 0; i < kNumAero; ++i) s.c[i] = (1.0 - f) * m.approach.c[i] + f * m.landing.c[i];
  return s;
}

double stall_shaped_lift(const AeroSet& s, double x) noexcept {
  const double cl_max = s[Aero::CL_max];
  const double x_peak = s[Aero::CL_ref] + s[Aero::CL_alpha] * (s[Aero::alpha_stall] - s[Aero::alpha_ref]);
  const double x_break = 2.0 * cl_max - x_peak;
  if (x <= x_break) return x;
  const double k = 1.0 / (4.0 * (cl_max - x_break));
  if (x <= x_peak) return x - k * (x - x_break) * (x - x_break);
  return std::max(cl_max - k * (x - x_peak) * (x - x_peak), s[Aero::post_stall_fraction] * cl_max);
}

AeroLoads aerodynamic_loads(const Model& m, const Data& d, const AirData& air, const double* x) noexcept {
  const double flap = 0.5 * (pos(x, Control::inner_flaps) + pos(x, Control::outer_flaps));
  const AeroSet s = blended_aero_set(m, flap);
  const Increment inc = surface_increments(m, d, s, x);

  const double V = air.V_mps;
  const double c_2V = m.mac_m / (2.0 * V), b_2V = m.span_m / (2.0 * V);
  const double p_hat = air.rates_b_radps.x() * b_2V;
  const double q_hat = air.rates_b_radps.y() * c_2V;
  const double r_hat = air.rates_b_radps.z() * b_2V;
  const double d_alpha = air.alpha_rad - s[Aero::alpha_ref];
  const double d_mach = air.mach - s[Aero::mach_ref];

  const double CL_wing_linear = s[Aero::CL_ref] + s[Aero::CL_alpha] * d_alpha;
  const double CL = stall_shaped_lift(s, CL_wing_linear) + s[Aero::CL_q] * q_hat +
                    s[Aero::CL_M] * d_mach + inc.CL;
  // Drag rises on the unstalled lift line, so it keeps growing through the stall.
  const double CD = s[Aero::CD0] + s[Aero::k_polar] * CL_wing_linear * CL_wing_linear + inc.CD;
  const double CY = s[Aero::CY_beta] * air.beta_rad + inc.CY;
  const double Cl = s[Aero::Cl_beta] * air.beta_rad + s[Aero::Cl_p] * p_hat + s[Aero::Cl_r] * r_hat + inc.Cl;
  const double Cm = s[Aero::Cm_ref] + s[Aero::Cm_alpha] * d_alpha + s[Aero::Cm_q] * q_hat +
                    s[Aero::Cm_M] * d_mach + inc.Cm;
  const double Cn = s[Aero::Cn_beta] * air.beta_rad + s[Aero::Cn_p] * p_hat + s[Aero::Cn_r] * r_hat + inc.Cn;

  // Lift and drag act in the stability axes of the current alpha.
  const double ca = std::cos(air.alpha_rad), sa = std::sin(air.alpha_rad);
  const double qS = air.qbar_Pa * m.wing_area_m2;
  const Eigen::Vector3d lift_dir(sa, 0.0, -ca), drag_dir(-ca, 0.0, -sa);
  AeroLoads out;
  out.force_b_N = qS * (CL * lift_dir + CD * drag_dir + Eigen::Vector3d(0.0, CY, 0.0));
  out.moment_b_Nm = qS * Eigen::Vector3d(m.span_m * Cl, m.mac_m * Cm, m.span_m * Cn);
  out.force_per_alphadot = qS * s[Aero::CL_alphadot] * c_2V * lift_dir;
  out.moment_per_alphadot = Eigen::Vector3d(0.0, qS * m.mac_m * s[Aero::Cm_alphadot] * c_2V, 0.0);
  return out;
}

}  // namespace b747::aircraft
