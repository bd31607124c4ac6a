// b747sim trim: the trim at a scenario's initial condition, degrees at the edge.
#include <initializer_list>
#include <numbers>

#include "app/commands.h"
#include "app/config_reader.h"
#include "app/exit_codes.h"

namespace b747::app {
namespace {

using aircraft::Control;

constexpr double kDeg = 180.0 / std::numbers::pi;

void row_deg(std::FILE* out, const char* label, std::initializer_list<double> values_rad, const char* which) {
  std::fprintf(out, "  %-14s", label);
  for (double v : values_rad) std::fprintf(out, " %9.3f", v * kDeg);
  std::fprintf(out, "  deg%s%s\n", *which ? "  " : "", which);
}

}  // namespace

OperatingPoint trim_scenario(const std::string& scenario_path, const std::vector<std::string>& overrides) {
  OperatingPoint op{load_config<Scenario>(scenario_path, overrides), {}, {}, {}};
  op.model = aircraft::build_model(*op.scenario.aircraft);
  op.data = aircraft::make_data(op.model);
  op.trim = aircraft::trim(op.model, op.data, op.scenario.initial);
  return op;
}

void print_trim(std::FILE* out, const OperatingPoint& op) {
  const aircraft::TrimSpec& s = op.scenario.initial;
  const aircraft::TrimResult& t = op.trim;
  // The servo positions and engine states that fly (outboard ailerons after the flap lockout).
  const aircraft::FlightState fs = aircraft::observe(op.model, op.data, t.x.data());
  const auto& at = fs.positions;
  std::fprintf(out, "trim of %s: h %.1f m, V_tas %.2f m/s (Mach %.3f, qbar %.0f Pa), heading %.1f deg,\n"
               "  flight path %.2f deg, turn rate %.2f deg/s, gear %s\n",
               op.scenario.name.c_str(), s.h_m, s.V_tas_mps, fs.mach, fs.qbar_Pa, s.heading_deg,
               s.flight_path_deg, s.turn_rate_deg_s, s.gear_down ? "down" : "up");
  row_deg(out, "alpha", {t.alpha_rad}, "");
  row_deg(out, "theta", {t.theta_rad}, "");
  row_deg(out, "phi", {t.phi_rad}, "");
  row_deg(out, "beta", {t.beta_rad}, "");
  row_deg(out, "flap", {at[Control::inner_flaps], at[Control::outer_flaps]}, "inner, outer");
  row_deg(out, "stabilizer", {at[Control::stabilizer]}, "");
  row_deg(out, "elevator",
          {at[Control::left_outer_elevator], at[Control::left_inner_elevator],
           at[Control::right_inner_elevator], at[Control::right_outer_elevator]},
          "left outer, left inner, right inner, right outer");
  row_deg(out, "aileron",
          {at[Control::left_outer_aileron], at[Control::left_inner_aileron],
           at[Control::right_inner_aileron], at[Control::right_outer_aileron]},
          "left outer, left inner, right inner, right outer");
  row_deg(out, "rudder", {at[Control::upper_rudder], at[Control::lower_rudder]}, "upper, lower");
  std::fprintf(out, "  %-14s", "EPR");
  for (double e : fs.epr) std::fprintf(out, " %9.4f", e);
  std::fprintf(out, "       engines 1-4\n  %-14s", "thrust");
  for (double f : fs.thrust_N) std::fprintf(out, " %9.2f", f / 1000.0);
  std::fprintf(out, "  kN   engines 1-4\n");
  std::fprintf(out, "  %-14s %9.2e\n  %-14s %9d\n", "residual norm", t.residual_norm, "iterations", t.iterations);
}

int trim_command(const OperatingPointArgs& args) {
  print_trim(stdout, trim_scenario(args.scenario_path, args.overrides));
  return to_int(ExitCode::completed);
}

}  // namespace b747::app
