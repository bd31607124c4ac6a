// MIL-F-8785C Dryden turbulence (u, v, w, p, q, r) for one aircraft, stepped once per plant tick.
// Frozen field sampled at the true airspeed; components in body axes (x forward, y right,
// z down), the MIL-F-8785C medium/high-altitude convention, used here at every altitude.
// Sigma and L follow h and V every step. Reproducible: the same run seed gives a
// bit-identical sequence. See docs/turbulence-sensors.md.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "aircraft/dryden_filters.h"
#include "aircraft/dryden_scales.h"
#include "aircraft/gust.h"

namespace b747::aircraft {

struct TurbulenceParams {
  TurbulenceIntensity intensity = TurbulenceIntensity::off;
  template <class V>
  void visit(V& v) {
    v.choice("intensity", intensity,
             {{"off", TurbulenceIntensity::off},
              {"light", TurbulenceIntensity::light},
              {"moderate", TurbulenceIntensity::moderate},
              {"severe", TurbulenceIntensity::severe}});
  }
};

class DrydenTurbulence {
 public:
  // wingspan_m sets the rate-gust filters (MIL-F-8785C b); dt_s is the plant tick; the
  // turbulence engine seed is derived from run_seed (stream "turbulence").
  DrydenTurbulence(const TurbulenceParams& params, double wingspan_m, double dt_s,
                   std::uint64_t run_seed);

  // The gust sample of this step at true airspeed V_tas_mps and altitude above ground
  // h_agl_m, then advances the filters by dt. (The app draws it one tick ahead and ramps the
  // plant's gust linearly between samples: docs/turbulence-sensors.md, "Between ticks".) The first call draws the filter states
  // from their stationary distribution, so statistics hold from t = 0. Rate gusts use the
  // convention p_air = p - p_g (gust.h): q_g = -dw_g/dx, r_g = +dv_g/dx, p_g = dw_g/dy.
  Gust step(double V_tas_mps, double h_agl_m);

  // Back to the state right after construction: the same sequence is produced again.
  void reset();

  // Scales used by the last step (zero before the first), for logging.
  const DrydenScales& scales() const { return scales_; }
  double sigma_p_radps() const { return sigma_p_radps_; }

 private:
  void draw_stationary_state(double tau_v_s, double tau_w_s, double tau_q_s, double tau_r_s);

  TurbulenceParams params_;
  double wingspan_m_;
  double dt_s_;
  std::uint64_t seed_;
  std::mt19937_64 engine_;
  bool started_ = false;
  DrydenScales scales_;
  double sigma_p_radps_ = 0;
  // Unit-variance filter states (dryden_filters.h).
  double x_u_ = 0, x_p_ = 0;
  Eigen::Vector2d x_v_ = Eigen::Vector2d::Zero(), x_w_ = Eigen::Vector2d::Zero();
  double z_q_ = 0, z_r_ = 0;  // lags of the unit w / v outputs for q_g / r_g
};

}  // namespace b747::aircraft
