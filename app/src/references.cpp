#include "app/references.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace b747::app {
namespace {

double nearest_equivalent(double angle_rad, double to_rad) {
  const double two_pi = 2.0 * std::numbers::pi;
  return angle_rad - two_pi * std::round((angle_rad - to_rad) / two_pi);
}

}  // namespace

ReferenceSchedule::ReferenceSchedule(Setpoints initial, std::vector<ReferenceEvent> events) {
  std::stable_sort(events.begin(), events.end(),
                   [](const ReferenceEvent& a, const ReferenceEvent& b) { return a.t_s < b.t_s; });
  steps_.push_back({-INFINITY, initial});
  for (const ReferenceEvent& e : events) {
    Setpoints next = steps_.back().value;
    if (e.h_m) next.h_m = *e.h_m;
    if (e.V_tas_mps) next.V_tas_mps = *e.V_tas_mps;
    if (e.psi_deg) next.psi_rad = nearest_equivalent(*e.psi_deg * std::numbers::pi / 180.0, next.psi_rad);
    steps_.push_back({e.t_s, next});
  }
}

Setpoints ReferenceSchedule::at(double t_s) const {
  // the last step whose time has come
  auto it = std::upper_bound(steps_.begin(), steps_.end(), t_s,
                             [](double t, const Step& s) { return t < s.t_s; });
  return std::prev(it)->value;
}

}  // namespace b747::app
