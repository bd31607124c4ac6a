// The Dormand–Prince 5(4) embedded Runge–Kutta pair (DOPRI5; Dormand & Prince 1980, with the
// step-size control of Hairer, Nørsett & Wanner, Solving ODEs I, II.4), local extrapolation
// (the 5th-order solution is propagated). A one-step method: a restart after a discontinuity
// costs one extra right-hand-side evaluation (the first stage can no longer reuse the last
// one, "first same as last") and keeps the step size, where CVODE starts over at order 1 with a
// fresh step-size estimate. Steps never cross the stop time of advance_to(); the steps of one
// advance_to() are of equal length so that none is a sliver. Sized at construction; stepping
// does not allocate.
#pragma once

#include <vector>

#include "app/integrator.h"

namespace b747::app {

class DormandPrinceIntegrator final : public Integrator {
 public:
  // absolute_tols: one per state, or empty to use settings.absolute_tol for all.
  DormandPrinceIntegrator(OdeSystem& system, const IntegratorSettings& settings, double t0_s,
                          const double* x0, const std::vector<double>& absolute_tols = {});

  const double* advance_to(double t_s) override;
  void reinit(double t_s, const double* x) override;

  const double* state() const override { return x_.data(); }
  double time_s() const override { return t_s_; }
  int size() const override { return n_; }
  IntegratorStats stats() const override { return stats_; }

 private:
  static constexpr int kStages = 7;
  // Evaluates stage `stage` at (t, x); false on a recoverable failure; throws on the others.
  bool evaluate(int stage, double t, const double* x);
  // One attempt from (t_s_, x_) with step h; true if accepted (x_, t_s_ advanced).
  bool attempt(double h, bool last_step, double t_end_s);
  double* k(int stage) { return k_.data() + static_cast<std::size_t>(stage) * n_; }

  OdeSystem& system_;
  IntegratorSettings settings_;
  int n_;
  double t_s_;
  double h_s_ = 0.0;          // the next step to try; 0 before the first step
  bool first_stage_valid_ = false;  // k(0) = f(t_s_, x_) with the current inputs
  std::vector<double> x_, x_new_, stage_x_, absolute_tols_;
  std::vector<double> k_;     // kStages · n, stage-major
  IntegratorStats stats_;
};

}  // namespace b747::app
