#include "aircraft/propulsion.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstddef>
#include <vector>

namespace b747::aircraft {
namespace {

// Bracketing cell and weight of v on an increasing axis, clamped to its ends.
void locate(const std::vector<double>& axis, double v, std::size_t& i, double& w) {
  const std::size_t n = axis.size();
  if (v <= axis.front()) { i = 0; w = 0.0; return; }
  if (v >= axis.back()) { i = n - 2; w = 1.0; return; }
  i = 0;
  while (v > axis[i + 1]) ++i;
  w = (v - axis[i]) / (axis[i + 1] - axis[i]);
}

double lapse(const Model& m, double mach, double h_m) {
  std::size_t im = 0, ih = 0;
  double wm = 0, wh = 0;
  locate(m.lapse_mach, mach, im, wm);
  locate(m.lapse_altitude_m, h_m, ih, wh);
  const std::size_t nm = m.lapse_mach.size();
  const auto at = [&](std::size_t h, std::size_t k) { return m.lapse[h * nm + k]; };
  const double lo = (1 - wm) * at(ih, im) + wm * at(ih, im + 1);
  const double hi = (1 - wm) * at(ih + 1, im) + wm * at(ih + 1, im + 1);
  return (1 - wh) * lo + wh * hi;
}

}  // namespace

double engine_thrust_N(const Model& m, double epr, double mach, double h_m) noexcept {
  const double span = (epr - m.epr_idle) / (m.epr_max - m.epr_idle);
  const double fraction = std::max(0.0, m.idle_thrust_fraction + (1.0 - m.idle_thrust_fraction) * span);
  return m.rated_thrust_N * lapse(m, mach, h_m) * fraction;
}

PropulsionLoads propulsion_loads(const Model& m, const Data& d, const double* x, double mach,
                                 double h_m) noexcept {
  PropulsionLoads out;
  for (std::size_t i = 0; i < kNumEngines; ++i) {
    const Control c = static_cast<Control>(index(Control::engine_1) + i);
    const ActiveFault& f = d.faults[c];
    const bool dead = d.engine_separated[i] ||
                      (f.active && (f.kind == FaultKind::engine_failure || f.kind == FaultKind::engine_separation));
    const double T = dead ? 0.0 : d.effectiveness[c] * engine_thrust_N(m, x[servo_state(c)], mach, h_m);
    out.thrust_N[i] = T;
    const Eigen::Vector3d F = T * m.thrust_direction_b;
    out.force_b_N += F;
    out.moment_cg_b_Nm += (m.engines[i].position_b_m - d.mass.cg_b_m).cross(F);
  }
  return out;
}

}  // namespace b747::aircraft
