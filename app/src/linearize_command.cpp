// b747sim linearize: trim, linearise about the trim, write lin.h5, print the modes.
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>

#include "app/commands.h"
#include "app/config_writer.h"
#include "app/exit_codes.h"
#include "linearization_file.h"

namespace b747::app {
namespace {

using aircraft::Mode;
using aircraft::ModeKind;

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

const Mode* find(const std::vector<Mode>& modes, ModeKind kind) {
  for (const Mode& m : modes)
    if (m.kind == kind) return &m;
  return nullptr;
}

double wn(const Mode* m) { return m ? m->wn_radps : kNone; }
double zeta(const Mode* m) { return m ? m->zeta : kNone; }
double tau(const Mode* m) { return m ? m->time_constant_s : kNone; }

void print_value(std::FILE* out, double v, const char* format) {
  if (std::isnan(v)) std::fprintf(out, " %10s", "-");
  else std::fprintf(out, format, v);
}

void print_row(std::FILE* out, const char* name, double wn_radps, double zeta_, double tau_s) {
  std::fprintf(out, "  %-13s", name);
  print_value(out, wn_radps, " %10.4f");
  print_value(out, zeta_, " %10.4f");
  print_value(out, tau_s, " %10.3f");
  std::fprintf(out, "\n");
}

}  // namespace

ModeTable mode_table(const std::vector<Mode>& modes) {
  const Mode* sp = find(modes, ModeKind::short_period);
  const Mode* ph = find(modes, ModeKind::phugoid);
  const Mode* dr = find(modes, ModeKind::dutch_roll);
  return ModeTable{wn(sp), zeta(sp), wn(ph), zeta(ph), wn(dr), zeta(dr),
                   tau(find(modes, ModeKind::roll)), tau(find(modes, ModeKind::spiral))};
}

void print_modes(std::FILE* out, const ModeTable& m) {
  std::fprintf(out, "modes (bare airframe)\n  %-13s %10s %10s %10s\n", "mode", "wn rad/s", "zeta", "tau s");
  print_row(out, "short period", m.short_period_wn_radps, m.short_period_zeta, kNone);
  print_row(out, "phugoid", m.phugoid_wn_radps, m.phugoid_zeta, kNone);
  print_row(out, "Dutch roll", m.dutch_roll_wn_radps, m.dutch_roll_zeta, kNone);
  print_row(out, "roll", kNone, kNone, m.roll_tau_s);
  print_row(out, "spiral", kNone, kNone, m.spiral_tau_s);
}

int linearize_command(const OperatingPointArgs& args) {
  const OperatingPoint op = trim_scenario(args.scenario_path, args.overrides);
  aircraft::LinearModel lin;
  try {
    lin = aircraft::linearize(op.model, op.data, op.trim.x, op.trim.u);
  } catch (const std::invalid_argument& e) {
    std::cerr << "b747sim: cannot linearize at the trim: " << e.what() << '\n';
    return to_int(ExitCode::usage);
  }
  const ModeTable modes = mode_table(aircraft::rigid_body_modes(lin));
  write_linearization(args.output_path, Linearization{lin, op.trim.x, op.trim.u, modes, to_yaml(op.scenario),
                                                      op.scenario.name, op.trim.residual_norm,
                                                      op.trim.iterations});
  print_trim(stdout, op);
  print_modes(stdout, modes);
  std::printf("A %zux%zu, B %zux%zu, C %zux%zu, D %zux%zu written to %s\n", static_cast<std::size_t>(lin.A.rows()),
              static_cast<std::size_t>(lin.A.cols()), static_cast<std::size_t>(lin.B.rows()),
              static_cast<std::size_t>(lin.B.cols()), static_cast<std::size_t>(lin.C.rows()),
              static_cast<std::size_t>(lin.C.cols()), static_cast<std::size_t>(lin.D.rows()),
              static_cast<std::size_t>(lin.D.cols()), args.output_path.c_str());
  return to_int(ExitCode::completed);
}

}  // namespace b747::app
