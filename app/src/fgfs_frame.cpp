#include <algorithm>
#include <cmath>
#include <numbers>

#include "aircraft/atmosphere.h"
#include "aircraft/state.h"
#include "app/fgfs_live.h"

namespace b747::app::fgfs {
namespace {

using aircraft::Control;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kWgs84A_m = 6378137.0;
constexpr double kWgs84F = 1.0 / 298.257223563;
constexpr double kVisibility_m = 20000.0;

}  // namespace

Geodetic flat_earth_geodetic(const GeoOrigin& origin, double x_north_m, double y_east_m) noexcept {
  const double lat0 = origin.latitude_deg * kDeg;
  const double e2 = kWgs84F * (2.0 - kWgs84F);
  const double s = std::sin(lat0);
  const double w = 1.0 - e2 * s * s;
  const double meridian_m = kWgs84A_m * (1.0 - e2) / (w * std::sqrt(w));
  const double prime_vertical_m = kWgs84A_m / std::sqrt(w);
  return Geodetic{.latitude_rad = lat0 + x_north_m / meridian_m,
                  .longitude_rad = origin.longitude_deg * kDeg + y_east_m / (prime_vertical_m * std::cos(lat0))};
}

double calibrated_airspeed_mps(double mach, double pressure_Pa) noexcept {
  const aircraft::AirState sea_level = aircraft::isa(0.0);
  const double impact_Pa = pressure_Pa * (std::pow(1.0 + 0.2 * mach * mach, 3.5) - 1.0);
  return sea_level.speed_of_sound_mps *
         std::sqrt(5.0 * (std::pow(impact_Pa / sea_level.pressure_Pa + 1.0, 2.0 / 7.0) - 1.0));
}

FrameBuilder::FrameBuilder(const aircraft::Model& model, const GeoOrigin& origin) : origin_(origin) {
  for (Control c : aircraft::all_controls()) {
    const double stop = std::max(std::abs(model.servos[c].min), std::abs(model.servos[c].max));
    full_scale_[c] = stop > 0.0 ? stop : 1.0;
  }
}

NativeFdmFrame FrameBuilder::frame(double t_s, const aircraft::FlightState& s, const double* x) noexcept {
  NativeFdmFrame f;
  const Geodetic where = flat_earth_geodetic(origin_, s.x_north_m, s.y_east_m);
  f.latitude_rad = where.latitude_rad;
  f.longitude_rad = where.longitude_rad;
  f.altitude_m = s.h_m;
  f.agl_m = s.h_m;  // the model's ground is the sea-level plane
  f.phi_rad = s.phi_rad;
  f.theta_rad = s.theta_rad;
  f.psi_rad = std::remainder(s.psi_rad - std::numbers::pi, 2.0 * std::numbers::pi) + std::numbers::pi;
  f.alpha_rad = s.alpha_rad;
  f.beta_rad = s.beta_rad;

  const double sphi = std::sin(s.phi_rad), cphi = std::cos(s.phi_rad);
  const double ttheta = std::tan(s.theta_rad), ctheta = std::cos(s.theta_rad);
  f.phidot_radps = s.p_radps + (s.q_radps * sphi + s.r_radps * cphi) * ttheta;
  f.thetadot_radps = s.q_radps * cphi - s.r_radps * sphi;
  f.psidot_radps = (s.q_radps * sphi + s.r_radps * cphi) / ctheta;

  const Eigen::Matrix3d C_b_to_n = aircraft::rotation_body_to_ned(aircraft::quaternion_of(x));
  const Eigen::Vector3d v_b(x[aircraft::kU], x[aircraft::kV], x[aircraft::kW]);
  const Eigen::Vector3d v_n = C_b_to_n * v_b;
  f.velocity_b_mps = {v_b.x(), v_b.y(), v_b.z()};
  f.velocity_n_mps = {v_n.x(), v_n.y(), v_n.z()};
  f.climb_rate_mps = -v_n.z();
  f.vcas_mps = calibrated_airspeed_mps(s.mach, aircraft::isa(s.h_m).pressure_Pa);

  // Specific force = acceleration - gravity; the first frame is taken as unaccelerated.
  Eigen::Vector3d accel_n = Eigen::Vector3d::Zero();
  if (have_previous_ && t_s > previous_t_s_) {
    const Eigen::Vector3d before(previous_velocity_n_mps_[0], previous_velocity_n_mps_[1],
                                 previous_velocity_n_mps_[2]);
    accel_n = (v_n - before) / (t_s - previous_t_s_);
  }
  have_previous_ = true;
  previous_t_s_ = t_s;
  previous_velocity_n_mps_ = f.velocity_n_mps;
  const Eigen::Vector3d specific_b =
      C_b_to_n.transpose() * (accel_n - Eigen::Vector3d(0.0, 0.0, aircraft::kGravity_mps2));
  f.accel_pilot_b_mps2 = {specific_b.x(), specific_b.y(), specific_b.z()};
  f.slip_deg = s.beta_rad / kDeg;  // what JSBSim sends in this field

  f.num_engines = aircraft::kNumEngines;
  for (std::size_t e = 0; e < aircraft::kNumEngines; ++e)
    f.engine_state[e] = s.thrust_N[e] > 0.0 ? EngineState::running : EngineState::off;
  f.num_wheels = kMaxWheels;
  f.gear_position.fill(s.positions[Control::landing_gear]);
  f.unix_time_s = kSceneUnixTime_s;
  f.visibility_m = kVisibility_m;

  auto mean_normalised = [&](std::initializer_list<Control> controls) {
    double sum = 0.0;
    for (Control c : controls) sum += s.positions[c] / full_scale_[c];
    return sum / static_cast<double>(controls.size());
  };
  f.elevator = mean_normalised({Control::right_inner_elevator, Control::left_inner_elevator,
                                Control::right_outer_elevator, Control::left_outer_elevator});
  f.left_aileron = mean_normalised({Control::left_inner_aileron, Control::left_outer_aileron});
  f.right_aileron = mean_normalised({Control::right_inner_aileron, Control::right_outer_aileron});
  f.left_flap = f.right_flap = mean_normalised({Control::inner_flaps, Control::outer_flaps});
  f.rudder = mean_normalised({Control::upper_rudder, Control::lower_rudder});
  f.spoilers = mean_normalised({Control::spoiler_01, Control::spoiler_02, Control::spoiler_03,
                                Control::spoiler_04, Control::spoiler_05, Control::spoiler_06,
                                Control::spoiler_07, Control::spoiler_08, Control::spoiler_09,
                                Control::spoiler_10, Control::spoiler_11, Control::spoiler_12});
  return f;
}

}  // namespace b747::app::fgfs
