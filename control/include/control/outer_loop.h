// The outer loop of the paper (eqs. 1-2): altitude error → pitch-angle reference (plus α),
// heading error → roll-angle reference; the airspeed reference passes through. Errors are
// measured − reference, as the paper writes them, so the proportional gains are negative.
// Each PID has its own output limit and anti-windup (control/pid.h); the α term of eq. 1 is
// added after the limit, so the limit bounds the commanded flight-path angle. That α may be
// low-passed (alpha_filter_s): a gust moves the measured α at once, and an unfiltered α makes
// the pitch reference follow every gust and the short-period motion the inner loop itself
// causes.
#pragma once

#include "control/pid.h"

namespace b747::control {

struct OuterLoopParams {
  double kp_theta = 0.0, ki_theta = 0.0, kd_theta = 0.0;  // rad per m, per m·s, per m/s
  double gamma_min_rad = 0.0, gamma_max_rad = 0.0;        // limit of the PID part of eq. 1
  double kp_phi = 0.0, ki_phi = 0.0, kd_phi = 0.0;        // rad per rad, per rad·s, per rad/s
  double phi_max_rad = 0.0;                               // bank limit, symmetric
  double alpha_filter_s = 0.0;  // optional; time constant of the α low-pass, 0 = none (the paper)
  double h_integration_band_m = 0.0;  // optional; eq. 1 integrates only while |h − h_ref| ≤ band, 0 = always
  double h_derivative_filter_s = 0.0;  // optional; low-pass on eq. 1's altitude rate, 0 = none (the paper)

  template <class V> void visit(V& v) {
    v.field("kp_theta", kp_theta, -1.0, 0.0);
    v.field("ki_theta", ki_theta, -1.0, 0.0);
    v.field("kd_theta", kd_theta, -10.0, 0.0);
    v.field("gamma_min_rad", gamma_min_rad, -0.5, 0.0);
    v.field("gamma_max_rad", gamma_max_rad, 0.0, 0.5);
    v.field("kp_phi", kp_phi, -10.0, 0.0);
    v.field("ki_phi", ki_phi, -10.0, 0.0);
    v.field("kd_phi", kd_phi, -100.0, 0.0);
    v.field("phi_max_rad", phi_max_rad, 0.0, 1.0);
    v.optional("alpha_filter_s", alpha_filter_s, 0.0, 60.0);
    v.optional("h_integration_band_m", h_integration_band_m, 0.0, 1.0e4);
    v.optional("h_derivative_filter_s", h_derivative_filter_s, 0.0, 60.0);
  }

  // Each PID needs a nonempty output range.
  template <class C> void check(C& c) const {
    if (!(gamma_min_rad < gamma_max_rad)) c.fail("gamma_max_rad", "must exceed gamma_min_rad");
    if (!(phi_max_rad > 0.0)) c.fail("phi_max_rad", "must be > 0");
  }
};

struct OuterLoopCommand {
  double theta_ref_rad = 0.0;
  double phi_ref_rad = 0.0;
  double V_tas_ref_mps = 0.0;
};

class OuterLoop {
 public:
  explicit OuterLoop(const OuterLoopParams& params);

  void reset();
  OuterLoopCommand step(double dt_s, double h_m, double h_ref_m, double psi_rad, double psi_ref_rad,
                        double alpha_rad, double V_tas_ref_mps);

 private:
  Pid altitude_;
  Pid heading_;
  double alpha_filter_s_;
  double alpha_filtered_rad_ = 0.0;
  bool started_ = false;
};

}  // namespace b747::control
