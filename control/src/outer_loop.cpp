#include "control/outer_loop.h"

#include <cmath>

namespace b747::control {

OuterLoop::OuterLoop(const OuterLoopParams& p)
    : altitude_({.kp = p.kp_theta, .ki = p.ki_theta, .kd = p.kd_theta,
                 .out_min = p.gamma_min_rad, .out_max = p.gamma_max_rad,
                 .integration_band = p.h_integration_band_m, .derivative_filter_s = p.h_derivative_filter_s}),
      heading_({.kp = p.kp_phi, .ki = p.ki_phi, .kd = p.kd_phi,
                .out_min = -p.phi_max_rad, .out_max = p.phi_max_rad}),
      alpha_filter_s_(p.alpha_filter_s) {}

void OuterLoop::reset() {
  altitude_.reset();
  heading_.reset();
  started_ = false;
}

OuterLoopCommand OuterLoop::step(double dt_s, double h_m, double h_ref_m, double psi_rad,
                                 double psi_ref_rad, double alpha_rad, double V_tas_ref_mps) {
  // exact discretisation of 1 / (1 + tau s) under a held input; starts at the first sample
  alpha_filtered_rad_ = !started_ || alpha_filter_s_ == 0.0
                            ? alpha_rad
                            : alpha_rad + (alpha_filtered_rad_ - alpha_rad) * std::exp(-dt_s / alpha_filter_s_);
  started_ = true;
  return {.theta_ref_rad = altitude_.step(h_m - h_ref_m, dt_s) + alpha_filtered_rad_,
          .phi_ref_rad = heading_.step(psi_rad - psi_ref_rad, dt_s),
          .V_tas_ref_mps = V_tas_ref_mps};
}

}  // namespace b747::control
