// The fixed-rate loop that drives a run. An integer tick k at 100 Hz is the only clock
// (t_k = k · tick_s, never accumulated). Within a tick the order is fixed:
//
//   1. the stages, in the order they were added, each on the ticks where k % every_n_ticks == 0
//      (the 747 run adds: sensors → classifier → outer loop → inner loop → actuator commands
//      → faults → log);
//   2. if a stage marked a discontinuity (new held inputs, a fault onset, a state jump),
//      the integrator is re-initialised at t_k (an input continuous in t needs no mark);
//   3. the plant is integrated from t_k to t_{k+1} with t_{k+1} as a stop time.
//
// So the record a stage logs at t_k holds x(t_k) and the inputs applied on [t_k, t_{k+1}).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "app/integrator.h"

namespace b747::app {

struct Tick {
  std::int64_t k = 0;
  double t_s = 0.0;
  const double* x = nullptr;  // plant state at t_k
};

enum class LoopEnd { completed, interrupted };

class TickLoop {
 public:
  explicit TickLoop(double tick_s);

  void add_stage(std::string name, int every_n_ticks, std::function<void(const Tick&)> stage);

  // A stage calls this when what the right-hand side sees jumps at this tick; the integrator
  // restarts there. The state itself may be replaced through `replace_state`.
  void mark_discontinuity() { discontinuity_ = true; }
  void replace_state(const double* x);

  // Runs ticks 0 .. n_ticks-1 (ending at t = n_ticks · tick_s). Stops early, between ticks, when
  // *stop becomes true. Integration failures propagate as IntegrationError; the tick at which
  // that happened is last_tick().
  LoopEnd run(Integrator& integrator, std::int64_t n_ticks, const std::atomic<bool>* stop);

  double tick_s() const { return tick_s_; }
  std::int64_t last_tick() const { return last_tick_; }

 private:
  struct Stage {
    std::string name;
    int every_n_ticks;
    std::function<void(const Tick&)> run;
  };
  double tick_s_;
  std::vector<Stage> stages_;
  bool discontinuity_ = false;
  const double* replacement_ = nullptr;
  std::int64_t last_tick_ = -1;
};

}  // namespace b747::app
