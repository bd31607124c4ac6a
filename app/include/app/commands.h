// The `b747sim trim` and `b747sim linearize` subcommands (docs/trim-linearize.md): a scenario's
// aircraft trimmed at its `initial` condition, printed in degrees, and its linearisation about
// that trim written to HDF5 with the named rigid-body modes.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "aircraft/linearize.h"
#include "aircraft/plant.h"
#include "aircraft/trim.h"
#include "app/scenario.h"

namespace b747::app {

struct OperatingPointArgs {
  std::string scenario_path;
  std::vector<std::string> overrides;  // --set KEY.PATH=VALUE
  std::string output_path;             // linearize only
};

// The scenario, its aircraft, and the trim at its initial condition.
struct OperatingPoint {
  Scenario scenario;
  aircraft::Model model;
  aircraft::Data data;
  aircraft::TrimResult trim;
};

// Throws ConfigError for a bad scenario and aircraft::TrimError when the trim fails.
OperatingPoint trim_scenario(const std::string& scenario_path, const std::vector<std::string>& overrides);

// Angles and surfaces in degrees, one row per quantity, one column per surface or engine.
void print_trim(std::FILE* out, const OperatingPoint& op);

// The five named modes of the bare airframe; NaN where rigid_body_modes() named none.
struct ModeTable {
  double short_period_wn_radps, short_period_zeta;
  double phugoid_wn_radps, phugoid_zeta;
  double dutch_roll_wn_radps, dutch_roll_zeta;
  double roll_tau_s, spiral_tau_s;  // -1/lambda: negative for a divergent root
};
ModeTable mode_table(const std::vector<aircraft::Mode>& modes);
void print_modes(std::FILE* out, const ModeTable& modes);

// Exit codes (app/exit_codes.h): 0; the caller maps ConfigError and TrimError to 2 and
// LogError (the file cannot be written) to 4.
int trim_command(const OperatingPointArgs& args);
int linearize_command(const OperatingPointArgs& args);

}  // namespace b747::app
