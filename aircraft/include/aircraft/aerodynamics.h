// Aerodynamic forces and moments: CR-2144 coefficient build-up about the published trim point,
// blended between flaps 20 / gear up (FC2) and flaps 30 / gear down (FC1), a synthesised stall,
// and one contribution per Table A1 surface.
#pragma once

#include <Eigen/Core>

#include "aircraft/model.h"
#include "aircraft/plant.h"

namespace b747::aircraft {

struct AirData {
  double V_mps = 0, alpha_rad = 0, beta_rad = 0, mach = 0, qbar_Pa = 0;
  Eigen::Vector3d rates_b_radps = Eigen::Vector3d::Zero();  // body rates relative to the air
};

// Loads about the aerodynamic reference point (25 % MAC), body axes. The alpha-rate terms are
// returned apart, per rad/s of alpha-dot, so the caller can solve the alpha-dot loop exactly.
struct AeroLoads {
  Eigen::Vector3d force_b_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_b_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_per_alphadot = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_per_alphadot = Eigen::Vector3d::Zero();
};

// Coefficient set at a mean flap angle: linear blend between the two published configurations,
// clamped to their range. The gear acts through its own drag increment only.
AeroSet blended_aero_set(const Model& model, double flap_rad) noexcept;

// Static lift of the wing-body against the linear lift line, with the synthesised stall rounding.
double stall_shaped_lift(const AeroSet& set, double CL_linear) noexcept;

// Loads with servo positions taken from the state x (kNumStates values).
AeroLoads aerodynamic_loads(const Model& model, const Data& data, const AirData& air,
                            const double* x) noexcept;

}  // namespace b747::aircraft
