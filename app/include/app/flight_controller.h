// What flies the aircraft: every 10th tick it gets the Table 2 sensor outputs and the
// references, and sets the commands the servos hold for the next 0.1 s. It never sees the
// plant's state. Implementations: open loop (trim held), the baseline autopilot, the
// fault-tolerant SPC of the paper, and the excitation that records identification data.
#pragma once

#include "aircraft/outputs.h"
#include "aircraft/plant.h"
#include "app/references.h"

namespace b747::app {

class FlightController {
 public:
  virtual ~FlightController() = default;

  // Called at t_s = k · 0.1 s with the commands in force; writes the next ones.
  virtual void step(double t_s, const aircraft::Outputs& measured, const Setpoints& references,
                    aircraft::Commands& commands) = 0;
};

}  // namespace b747::app
