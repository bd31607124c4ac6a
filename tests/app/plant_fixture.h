// The configured 747 (config/b747_100_200.yaml through the strict app reader), the paper's
// condition and the aerodynamic coefficients of a state, shared by the tests of the real plant.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <string>

#include "aircraft/aerodynamics.h"
#include "aircraft/aircraft_params.h"
#include "aircraft/model.h"
#include "aircraft/plant.h"
#include "aircraft/trim.h"
#include "app/config_reader.h"

namespace b747::aircraft::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;
inline constexpr double kFt = 0.3048;

inline const AircraftParams& params() {
  static const AircraftParams p =
      app::load_config<AircraftParams>(std::string(B747SIM_SOURCE_DIR) + "/config/b747_100_200.yaml");
  return p;
}

inline const Model& model() {
  static const Model m = build_model(params());
  return m;
}

inline TrimSpec level(double h_m, double V_mps, double flap_deg, bool gear_down) {
  TrimSpec s;
  s.h_m = h_m;
  s.V_tas_mps = V_mps;
  s.flap_deg = flap_deg;
  s.gear_down = gear_down;
  return s;
}

// The paper's initial condition (Sec. V): 980 m, 92.6 m/s, heading 180 deg; flaps 20 / gear up.
inline TrimSpec paper_condition() {
  TrimSpec s = level(980.0, 92.6, 20.0, false);
  s.heading_deg = 180.0;
  return s;
}

// Aerodynamic coefficients: lift and drag in stability axes, moments in body axes about the
// aerodynamic reference.
struct Coefficients {
  double CL = 0, CD = 0, CY = 0, Cl = 0, Cm = 0, Cn = 0;
};

inline Coefficients coefficients(const Model& m, const Data& d, const State& x) {
  const FlightState fs = observe(m, d, x.data());
  AirData air;
  air.V_mps = fs.V_tas_mps;
  air.alpha_rad = fs.alpha_rad;
  air.beta_rad = fs.beta_rad;
  air.mach = fs.mach;
  air.qbar_Pa = fs.qbar_Pa;
  air.rates_b_radps = Eigen::Vector3d(fs.p_radps, fs.q_radps, fs.r_radps);
  const AeroLoads l = aerodynamic_loads(m, d, air, x.data());
  const double qS = fs.qbar_Pa * m.wing_area_m2, ca = std::cos(fs.alpha_rad), sa = std::sin(fs.alpha_rad);
  Coefficients c;
  c.CL = l.force_b_N.dot(Eigen::Vector3d(sa, 0, -ca)) / qS;
  c.CD = l.force_b_N.dot(Eigen::Vector3d(-ca, 0, -sa)) / qS;
  c.CY = l.force_b_N.y() / qS;
  c.Cl = l.moment_b_Nm.x() / (qS * m.span_m);
  c.Cm = l.moment_b_Nm.y() / (qS * m.mac_m);
  c.Cn = l.moment_b_Nm.z() / (qS * m.span_m);
  return c;
}

// Classic RK4 with the commands and gust held, as the app holds them over a tick.
inline State rk4(const Model& m, const Data& d, State x, const Commands& u, double t0, double t1, double dt) {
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

}  // namespace b747::aircraft::test
