// 6-DOF rigid-body equations over a flat, non-rotating Earth: NED position of the CG, body-axis
// velocity and rates, attitude quaternion (body to NED). Forces and moments are given about the
// CG in body axes; gravity is added here.
#pragma once

#include <Eigen/Core>

#include "aircraft/mass_properties.h"

namespace b747::aircraft {

// dv_b/dt = F/m + g_b - omega x v_b.
Eigen::Vector3d body_acceleration(const MassProperties& mass, const Eigen::Matrix3d& R_body_to_ned,
                                  const Eigen::Vector3d& v_b_mps, const Eigen::Vector3d& omega_b_radps,
                                  const Eigen::Vector3d& force_b_N) noexcept;

// Fills xdot[kXNorth .. kR] (the first kFirstServo entries of the plant state).
void rigid_body_derivatives(const MassProperties& mass, const double* x, const Eigen::Vector3d& force_b_N,
                            const Eigen::Vector3d& moment_cg_b_Nm, double* xdot) noexcept;

}  // namespace b747::aircraft
