// The gust as the plant's right-hand side sees it between two ticks: the straight line from the
// sample of t_k to the sample of t_{k+1}. A continuous input, so the integrator does not have to
// restart at every tick, as it must after a jump (docs/turbulence-sensors.md, "Between
// ticks"). Exact at both ends, bit for bit: at(t_k) is g_k, at(t_{k+1}) is g_{k+1}.
#pragma once

#include "aircraft/gust.h"

namespace b747::app {

class GustRamp {
 public:
  // The constant gust g from t_s on: the start of a run, before the first ramp.
  void hold(double t_s, const aircraft::Gust& g) {
    t_start_s_ = t_end_s_ = t_s;
    start_ = end_ = g;
  }

  // The next segment starts where this one ends and reaches g_end at t_end_s.
  void ramp_to(double t_end_s, const aircraft::Gust& g_end) {
    t_start_s_ = t_end_s_;
    start_ = end_;
    t_end_s_ = t_end_s;
    end_ = g_end;
  }

  // Linear on [t_start, t_end], held at the end samples outside.
  aircraft::Gust at(double t_s) const noexcept {
    if (!(t_s < t_end_s_)) return end_;
    if (!(t_s > t_start_s_)) return start_;
    const double s = (t_s - t_start_s_) / (t_end_s_ - t_start_s_);
    return {(1.0 - s) * start_.velocity_b_mps + s * end_.velocity_b_mps,
            (1.0 - s) * start_.rates_b_radps + s * end_.rates_b_radps};
  }

 private:
  double t_start_s_ = 0.0, t_end_s_ = 0.0;
  aircraft::Gust start_, end_;
};

}  // namespace b747::app
