#include "app/baseline_flight.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "app/config_error.h"

namespace b747::app {
namespace {

using aircraft::Control;

constexpr std::array kElevators = {Control::right_inner_elevator, Control::left_inner_elevator,
                                   Control::right_outer_elevator, Control::left_outer_elevator};
constexpr std::array kLeftAilerons = {Control::left_inner_aileron, Control::left_outer_aileron};
constexpr std::array kRightAilerons = {Control::right_inner_aileron, Control::right_outer_aileron};
// Table A1 controls 5-8 and 13-16: panels #1-#4 (left wing) and #9-#12 (right wing).
constexpr std::array kLeftFlightSpoilers = {Control::spoiler_01, Control::spoiler_02,
                                            Control::spoiler_03, Control::spoiler_04};
constexpr std::array kRightFlightSpoilers = {Control::spoiler_09, Control::spoiler_10,
                                             Control::spoiler_11, Control::spoiler_12};
constexpr std::array kRudders = {Control::upper_rudder, Control::lower_rudder};
constexpr std::array kEngines = {Control::engine_1, Control::engine_2, Control::engine_3,
                                 Control::engine_4};

template <std::size_t N>
double mean(const aircraft::Commands& u, const std::array<Control, N>& group) {
  double sum = 0.0;
  for (Control c : group) sum += u[c];
  return sum / static_cast<double>(N);
}

template <std::size_t N>
void add(aircraft::Commands& u, const std::array<Control, N>& group, double delta) {
  for (Control c : group) u[c] += delta;
}

// The autopilot flies increments around trim, so each trimmed command must lie inside its
// limits; which trim a scenario gives is known only now, so this is checked here, before the run.
void require_trim_within_limits(const control::BaselineParams& p, const control::BaselineCommands& trim) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  std::vector<std::string> errors;
  const auto within = [&](const char* keys, const char* what, double value, double lo, double hi, double unit,
                          const char* unit_name) {
    if (lo < value && value < hi) return;
    char text[200];
    std::snprintf(text, sizeof text, "controller.baseline: %s: the trimmed %s (%.3g%s) is not inside (%.3g, %.3g)",
                  keys, what, value / unit, unit_name, lo / unit, hi / unit);
    errors.emplace_back(text);
  };
  within("pitch.elevator_min_deg, pitch.elevator_max_deg", "elevator", trim.elevator_rad,
         p.pitch.elevator_min_deg * kDeg, p.pitch.elevator_max_deg * kDeg, kDeg, " deg");
  within("roll.aileron_max_deg", "aileron", trim.aileron_rad, -p.roll.aileron_max_deg * kDeg,
         p.roll.aileron_max_deg * kDeg, kDeg, " deg");
  within("yaw.rudder_max_deg", "rudder", trim.rudder_rad, -p.yaw.rudder_max_deg * kDeg, p.yaw.rudder_max_deg * kDeg,
         kDeg, " deg");
  within("speed.epr_min, speed.epr_max", "EPR", trim.epr, p.speed.epr_min, p.speed.epr_max, 1.0, "");
  if (!errors.empty()) throw ConfigError(std::move(errors));
}

const control::BaselineParams& checked(const control::BaselineParams& params, const aircraft::Commands& trim) {
  require_trim_within_limits(params, group_commands(trim));
  return params;
}

}  // namespace

control::BaselineCommands group_commands(const aircraft::Commands& u) {
  return {.elevator_rad = mean(u, kElevators),
          .aileron_rad = 0.5 * (mean(u, kLeftAilerons) - mean(u, kRightAilerons)),
          .roll_spoiler_rad = mean(u, kRightFlightSpoilers) - mean(u, kLeftFlightSpoilers),
          .rudder_rad = mean(u, kRudders),
          .epr = mean(u, kEngines)};
}

aircraft::Commands spread_commands(const aircraft::Commands& trim,
                                   const control::BaselineCommands& increment) {
  aircraft::Commands u = trim;
  add(u, kElevators, increment.elevator_rad);
  add(u, kLeftAilerons, increment.aileron_rad);
  add(u, kRightAilerons, -increment.aileron_rad);
  add(u, kRightFlightSpoilers, std::max(0.0, increment.roll_spoiler_rad));
  add(u, kLeftFlightSpoilers, std::max(0.0, -increment.roll_spoiler_rad));
  add(u, kRudders, increment.rudder_rad);
  add(u, kEngines, increment.epr);
  return u;
}

control::BaselineInputs baseline_inputs(const aircraft::Outputs& y, const Setpoints& refs) {
  using aircraft::Output;
  return {.phi_rad = y[Output::phi], .theta_rad = y[Output::theta], .psi_rad = y[Output::psi],
          .V_tas_mps = y[Output::V_tas], .alpha_rad = y[Output::alpha],
          .beta_rad = y[Output::beta], .h_m = y[Output::h],
          .h_ref_m = refs.h_m, .psi_ref_rad = refs.psi_rad, .V_ref_mps = refs.V_tas_mps};
}

BaselineFlight::BaselineFlight(const control::BaselineParams& params, const aircraft::Commands& trim)
    : trim_(trim), autopilot_(checked(params, trim), group_commands(trim)), commands_(trim) {}

const aircraft::Commands& BaselineFlight::step(const aircraft::Outputs& measured,
                                               const Setpoints& refs, double dt_s) {
  commands_ = spread_commands(trim_, autopilot_.step(baseline_inputs(measured, refs), dt_s));
  return commands_;
}

}  // namespace b747::app
