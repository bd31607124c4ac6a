// The file `b747sim linearize` writes (docs/trim-linearize.md, "lin.h5"): A, B, C, D as 2-D
// float64 datasets in C order, the names and units of their rows and columns, the operating
// point, and the rigid-body modes as scalar datasets.
#pragma once

#include <string>

#include "aircraft/linearize.h"
#include "aircraft/plant.h"
#include "app/commands.h"

namespace b747::app {

struct Linearization {
  const aircraft::LinearModel& lin;
  const aircraft::State& x0;      // the trim, in the plant's own state layout
  const aircraft::Commands& u0;
  ModeTable modes;
  std::string resolved_yaml;      // the scenario with its includes expanded
  std::string scenario_name;
  double trim_residual_norm = 0;
  int trim_iterations = 0;
};

// Creates (truncates) the file; throws LogError naming the object that failed.
void write_linearization(const std::string& path, const Linearization& record);

}  // namespace b747::app
