#include "app/tick_loop.h"

#include <stdexcept>

namespace b747::app {

TickLoop::TickLoop(double tick_s) : tick_s_(tick_s) {
  if (!(tick_s > 0.0)) throw std::invalid_argument("TickLoop: tick must be positive");
}

void TickLoop::add_stage(std::string name, int every_n_ticks, std::function<void(const Tick&)> stage) {
  if (every_n_ticks < 1) throw std::invalid_argument("TickLoop: stage '" + name + "' needs a rate divisor >= 1");
  stages_.push_back({std::move(name), every_n_ticks, std::move(stage)});
}

void TickLoop::replace_state(const double* x) {
  replacement_ = x;
  discontinuity_ = true;
}

LoopEnd TickLoop::run(Integrator& integrator, std::int64_t n_ticks, const std::atomic<bool>* stop) {
  for (std::int64_t k = 0; k < n_ticks; ++k) {
    last_tick_ = k;
    if (stop && stop->load(std::memory_order_relaxed)) return LoopEnd::interrupted;
    const Tick tick{k, static_cast<double>(k) * tick_s_, integrator.state()};
    for (const Stage& s : stages_)
      if (k % s.every_n_ticks == 0) s.run(tick);
    if (discontinuity_) {
      integrator.reinit(tick.t_s, replacement_ ? replacement_ : integrator.state());
      discontinuity_ = false;
      replacement_ = nullptr;
    }
    integrator.advance_to(static_cast<double>(k + 1) * tick_s_);
  }
  last_tick_ = n_ticks;
  return LoopEnd::completed;
}

}  // namespace b747::app
