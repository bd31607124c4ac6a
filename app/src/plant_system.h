// The aircraft as CVODE sees it: aircraft::derivatives with the commands held over the tick
// and the gust ramped linearly from the tick's sample to the next (gust_ramp.h), both set by
// the run's stages.
#pragma once

#include "aircraft/plant.h"
#include "app/gust_ramp.h"
#include "app/ode_system.h"

namespace b747::app {

class PlantSystem : public OdeSystem {
 public:
  PlantSystem(const aircraft::Model& model, const aircraft::Data& data)
      : model_(model), data_(data) {}

  aircraft::Commands commands;  // a change is a discontinuity: the stage marks it
  GustRamp gust;                // continuous in time: no restart needed

  int size() const override { return static_cast<int>(aircraft::kNumStates); }

  int derivatives(double t, const double* x, double* xdot) noexcept override {
    status_ = aircraft::derivatives(model_, data_, t, x, commands, gust.at(t), xdot);
    // a non-finite state is recoverable for CVODE (it retries with a smaller step); leaving the
    // aerodynamic envelope is judged by the run between ticks, not inside a trial step
    return status_ == aircraft::Status::non_finite_input ? 1 : 0;
  }

  const char* failure_reason() const noexcept override { return aircraft::describe(status_); }

  // Of the last evaluation, which CVODE makes near the end of each tick.
  aircraft::Status last_status() const { return status_; }

 private:
  const aircraft::Model& model_;
  const aircraft::Data& data_;
  aircraft::Status status_ = aircraft::Status::ok;
};

}  // namespace b747::app
