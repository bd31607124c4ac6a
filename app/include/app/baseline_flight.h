// The conventional autopilot flying the aircraft: Table 2 outputs and the h, ψ, V references in,
// the 30 Table A1 commands out. The grouping (the paper's Table 1, nominal column, plus the
// flight spoilers a classic 747 raises with the wheel):
//   elevators 17-20 together; ailerons 1-4 antisymmetric (right roll: left trailing edges down,
//   right ones up); flight spoilers 5-8 (left wing) or 13-16 (right wing) on the wing that goes
//   down; rudders 22-23 together; engines 26-29 one common EPR. The stabiliser, flaps, gear and
//   ground spoilers stay at trim: the baseline has no stabiliser authority.
#pragma once

#include "aircraft/outputs.h"
#include "aircraft/plant.h"
#include "app/references.h"
#include "control/baseline_autopilot.h"

namespace b747::app {

// The grouped view of a full command vector (mean of each group; aileron = (left - right) / 2).
control::BaselineCommands group_commands(const aircraft::Commands& u);

// u = trim + the grouped increments spread over their controls.
aircraft::Commands spread_commands(const aircraft::Commands& trim,
                                   const control::BaselineCommands& increment);

control::BaselineInputs baseline_inputs(const aircraft::Outputs& measured, const Setpoints& refs);

class BaselineFlight {
 public:
  // trim: the trim commands (aircraft::TrimResult::u) the flight starts from.
  BaselineFlight(const control::BaselineParams& params, const aircraft::Commands& trim);

  // One 10 Hz step; measured psi continuous (the sensor model's), refs from ReferenceSchedule.
  const aircraft::Commands& step(const aircraft::Outputs& measured, const Setpoints& refs,
                                 double dt_s);

  const aircraft::Commands& commands() const { return commands_; }
  const control::BaselineAutopilot& autopilot() const { return autopilot_; }

 private:
  aircraft::Commands trim_;
  control::BaselineAutopilot autopilot_;
  aircraft::Commands commands_;
};

}  // namespace b747::app
