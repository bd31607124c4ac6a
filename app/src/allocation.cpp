#include "app/allocation.h"

#include <algorithm>
#include <cmath>

namespace b747::app {
namespace {

using aircraft::Control;

// δa = δ_left − δ_right (config/b747_100_200.yaml): a positive aileron input rolls right.
SpcInput aileron() {
  return {"aileron",
          {{Control::left_inner_aileron, 0.5}, {Control::right_inner_aileron, -0.5},
           {Control::left_outer_aileron, 0.5}, {Control::right_outer_aileron, -0.5}}};
}
// Controls 5-8 are the left flight panels #1-#4, 13-16 the right ones #9-#12; a positive input
// raises the right panels (roll right), a negative one the left panels.
SpcInput spoiler() {
  return {"spoiler",
          {{Control::spoiler_09, 1.0, +1}, {Control::spoiler_10, 1.0, +1},
           {Control::spoiler_11, 1.0, +1}, {Control::spoiler_12, 1.0, +1},
           {Control::spoiler_01, -1.0, -1}, {Control::spoiler_02, -1.0, -1},
           {Control::spoiler_03, -1.0, -1}, {Control::spoiler_04, -1.0, -1}}};
}
SpcInput elevator() {
  return {"elevator",
          {{Control::right_inner_elevator, 1.0}, {Control::left_inner_elevator, 1.0},
           {Control::right_outer_elevator, 1.0}, {Control::left_outer_elevator, 1.0}}};
}
SpcInput stabilizer() { return {"stabilizer", {{Control::stabilizer, 1.0}}}; }
SpcInput rudder() { return {"rudder", {{Control::upper_rudder, 1.0}, {Control::lower_rudder, 1.0}}}; }
SpcInput engines(std::string name, std::vector<Control> which) {
  SpcInput in{std::move(name), {}, true};
  for (Control c : which) in.drives.push_back({c, 1.0});
  return in;
}

std::vector<SpcInput> table_1(InputSetKind kind) {
  using C = Control;
  switch (kind) {
    case InputSetKind::nominal:
      return {aileron(), elevator(), rudder(), engines("engine", {C::engine_1, C::engine_2, C::engine_3, C::engine_4})};
    case InputSetKind::elevator_lock:
      return {aileron(), stabilizer(), rudder(), engines("engine", {C::engine_1, C::engine_2, C::engine_3, C::engine_4})};
    case InputSetKind::unanticipated:
      return {aileron(), spoiler(), elevator(), stabilizer(), rudder(),
              engines("engine_left", {C::engine_1, C::engine_2}),
              engines("engine_right", {C::engine_3, C::engine_4})};
  }
  return {};
}

}  // namespace

int input_set_size(InputSetKind kind) { return static_cast<int>(table_1(kind).size()); }

std::string_view to_string(InputSetKind kind) {
  switch (kind) {
    case InputSetKind::nominal: return "nominal";
    case InputSetKind::elevator_lock: return "elevator_lock";
    case InputSetKind::unanticipated: return "unanticipated";
  }
  return "?";
}

InputSet::InputSet(InputSetKind kind, const aircraft::Commands& trim)
    : kind_(kind), trim_(trim), inputs_(table_1(kind)) {}

void InputSet::limits(const aircraft::Model& model, double dt_s, double* u_min, double* u_max,
                      double* rate_min, double* rate_max) const {
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    u_min[i] = -INFINITY, u_max[i] = INFINITY, rate_min[i] = -INFINITY, rate_max[i] = INFINITY;
    for (const Drive& d : inputs_[i].drives) {
      const aircraft::Servo& s = model.servos[d.control];
      // the input range that keeps this control within its stops, on the side it acts
      double lo = (s.min - trim_[d.control]) / d.gain, hi = (s.max - trim_[d.control]) / d.gain;
      if (lo > hi) std::swap(lo, hi);
      double up = s.rate_up * dt_s / std::abs(d.gain), down = s.rate_down * dt_s / std::abs(d.gain);
      if (d.gain < 0) std::swap(up, down);
      if (d.side <= 0) u_min[i] = std::max(u_min[i], lo);
      if (d.side >= 0) u_max[i] = std::min(u_max[i], hi);
      rate_min[i] = std::max(rate_min[i], -down);
      rate_max[i] = std::min(rate_max[i], up);
    }
  }
}

void InputSet::apply(const double* u, aircraft::Commands& commands) const {
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    for (const Drive& d : inputs_[i].drives) {
      const double v = (d.side == 0 || d.side * u[i] > 0.0) ? u[i] : 0.0;
      commands[d.control] = trim_[d.control] + d.gain * v;
    }
  }
}

void InputSet::read(const aircraft::Commands& commands, double* u) const {
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    u[i] = 0.0;
    for (int side : {-1, 0, 1}) {
      double sum = 0.0;
      int n = 0;
      for (const Drive& d : inputs_[i].drives) {
        if (d.side != side) continue;
        sum += (commands[d.control] - trim_[d.control]) / d.gain;
        ++n;
      }
      if (n > 0) u[i] += sum / n;
    }
  }
}

}  // namespace b747::app
