// Atmospheric disturbance handed to the aerodynamics: the air's own motion at one instant.
#pragma once

#include <Eigen/Core>

namespace b747::aircraft {

// Wind and turbulence in body axes (x forward, y right, z down). The air-relative velocity is
// v_body - velocity_b_mps; the turbulent angular rates (Dryden p_g, q_g, r_g) are subtracted
// from the body rates in the rate-damping terms.
struct Gust {
  Eigen::Vector3d velocity_b_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d rates_b_radps = Eigen::Vector3d::Zero();
};

}  // namespace b747::aircraft
