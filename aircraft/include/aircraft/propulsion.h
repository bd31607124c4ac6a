// JT9D-class engines commanded in EPR: EPR -> thrust map with idle thrust and a Mach/altitude
// lapse; the spool lag and rate limit are the engine servos' (see servo dynamics).
#pragma once

#include <Eigen/Core>

#include "aircraft/model.h"
#include "aircraft/plant.h"

namespace b747::aircraft {

// Thrust of one healthy engine at an EPR, Mach number and altitude.
double engine_thrust_N(const Model& model, double epr, double mach, double h_m) noexcept;

struct PropulsionLoads {
  Eigen::Vector3d force_b_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_cg_b_Nm = Eigen::Vector3d::Zero();  // about the current CG
  std::array<double, kNumEngines> thrust_N{};
};

PropulsionLoads propulsion_loads(const Model& model, const Data& data, const double* x,
                                 double mach, double h_m) noexcept;

}  // namespace b747::aircraft
