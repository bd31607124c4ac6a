#include "plant_channels.h"

#include <array>
#include <numbers>
#include <string>

namespace b747::app {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Surfaces are logged in degrees, engines in EPR, the gear as its 0..1 fraction.
const char* control_units(aircraft::Control c) {
  if (aircraft::is_engine(c)) return "1";
  return c == aircraft::Control::landing_gear ? "1" : "deg";
}

double control_to_log(aircraft::Control c, double value) {
  return aircraft::is_surface(c) ? value * kDeg : value;
}

}  // namespace

PlantChannels::PlantChannels(LogGroup& g) : group_(g) {
  h_m_ = g.add("h_m", "m", "altitude above mean sea level");
  V_tas_mps_ = g.add("V_tas_mps", "m/s", "true airspeed");
  alpha_deg_ = g.add("alpha_deg", "deg", "angle of attack");
  beta_deg_ = g.add("beta_deg", "deg", "sideslip angle");
  phi_deg_ = g.add("phi_deg", "deg", "roll angle");
  theta_deg_ = g.add("theta_deg", "deg", "pitch angle");
  psi_deg_ = g.add("psi_deg", "deg", "yaw angle, unwrapped (continuous through 180 deg)");
  p_degps_ = g.add("p_degps", "deg/s", "roll rate, body axes");
  q_degps_ = g.add("q_degps", "deg/s", "pitch rate, body axes");
  r_degps_ = g.add("r_degps", "deg/s", "yaw rate, body axes");
  x_north_m_ = g.add("x_north_m", "m", "position north of the start");
  y_east_m_ = g.add("y_east_m", "m", "position east of the start");
  mach_ = g.add("mach", "1", "Mach number");
  qbar_Pa_ = g.add("qbar_Pa", "Pa", "dynamic pressure");
  for (aircraft::Control c : aircraft::all_controls()) {
    const std::string n(aircraft::name(c));
    surfaces_[c] = g.add("surfaces/" + n, control_units(c), "actual position (servo output)");
    commands_[c] = g.add("commands/" + n, control_units(c), "commanded position (servo input)");
  }
  for (std::size_t e = 0; e < aircraft::kNumEngines; ++e)
    thrust_N_[e] = g.add("engines/thrust_" + std::to_string(e + 1) + "_N", "N", "engine thrust");
  constexpr std::array<const char*, 3> axis = {"u", "v", "w"}, rate = {"p", "q", "r"};
  for (std::size_t i = 0; i < 3; ++i) {
    wind_mps_[i] = g.add(std::string("wind/") + axis[i] + "_body_mps", "m/s",
                         "air-mass velocity (steady wind plus turbulence), body axes");
    wind_degps_[i] = g.add(std::string("wind/") + rate[i] + "_body_degps", "deg/s",
                           "turbulent angular rate of the air mass (Dryden rotary gust), body axes");
  }
}

void PlantChannels::record(double t_s, const aircraft::FlightState& s, const aircraft::Commands& u,
                           const aircraft::Gust& gust) {
  group_.begin_sample(t_s);
  group_.set(h_m_, s.h_m);
  group_.set(V_tas_mps_, s.V_tas_mps);
  group_.set(alpha_deg_, s.alpha_rad * kDeg);
  group_.set(beta_deg_, s.beta_rad * kDeg);
  group_.set(phi_deg_, s.phi_rad * kDeg);
  group_.set(theta_deg_, s.theta_rad * kDeg);
  group_.set(psi_deg_, s.psi_rad * kDeg);
  group_.set(p_degps_, s.p_radps * kDeg);
  group_.set(q_degps_, s.q_radps * kDeg);
  group_.set(r_degps_, s.r_radps * kDeg);
  group_.set(x_north_m_, s.x_north_m);
  group_.set(y_east_m_, s.y_east_m);
  group_.set(mach_, s.mach);
  group_.set(qbar_Pa_, s.qbar_Pa);
  for (aircraft::Control c : aircraft::all_controls()) {
    group_.set(surfaces_[c], control_to_log(c, s.positions[c]));
    group_.set(commands_[c], control_to_log(c, u[c]));
  }
  for (std::size_t e = 0; e < aircraft::kNumEngines; ++e) group_.set(thrust_N_[e], s.thrust_N[e]);
  for (int i = 0; i < 3; ++i) {
    group_.set(wind_mps_[i], gust.velocity_b_mps(i));
    group_.set(wind_degps_[i], gust.rates_b_radps(i) * kDeg);
  }
}

}  // namespace b747::app
