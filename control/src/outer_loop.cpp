#include "control/outer_loop.h"

namespace b747::control {

OuterLoop::OuterLoop(const OuterLoopParams& p)
    : altitude_({.kp = p.kp_theta, .ki = p.ki_theta, .kd = p.kd_theta,
                 .out_min = p.gamma_min_rad, .out_max = p.gamma_max_rad}),
      heading_({.kp = p.kp_phi, .ki = p.ki_phi, .kd = p.kd_phi,
                .out_min = -p.phi_max_rad, .out_max = p.phi_max_rad}) {}

void OuterLoop::reset() {
  altitude_.reset();
  heading_.reset();
}

OuterLoopCommand OuterLoop::step(double dt_s, double h_m, double h_ref_m, double psi_rad,
                                 double psi_ref_rad, double alpha_rad, double V_tas_ref_mps) {
  return {.theta_ref_rad = altitude_.step(h_m - h_ref_m, dt_s) + alpha_rad,
          .phi_ref_rad = heading_.step(psi_rad - psi_ref_rad, dt_s),
          .V_tas_ref_mps = V_tas_ref_mps};
}

}  // namespace b747::control
