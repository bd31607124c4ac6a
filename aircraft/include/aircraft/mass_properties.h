// Mass, CG and inertia tensor of the airframe as a rigid body, and the bookkeeping when a part
// (an engine on its pylon) leaves it. Body axes; positions from the aerodynamic reference point.
#pragma once

#include <Eigen/Core>

#include "aircraft/aircraft_params.h"

namespace b747::aircraft {

struct MassProperties {
  double mass_kg = 0;
  Eigen::Vector3d cg_b_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();          // about the CG
  Eigen::Matrix3d inverse_inertia_kgm2 = Eigen::Matrix3d::Zero();  // cached for the RHS
};

MassProperties mass_properties(const MassParams& p);

// The rigid body left when a point mass at position_b_m breaks away: mass, CG and the inertia
// about the new CG by the parallel-axis theorem. Throws std::invalid_argument if nothing is left.
MassProperties remove_point_mass(const MassProperties& body, double mass_kg,
                                 const Eigen::Vector3d& position_b_m);

}  // namespace b747::aircraft
