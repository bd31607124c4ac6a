// How the plant is integrated from tick to tick: the settings read from a scenario, the
// interface the tick loop drives, and the factory that picks the implementation.
//   bdf, adams: SUNDIALS CVODE (cvode_integrator.h), variable-order multistep methods;
//   dopri5:     the Dormand–Prince 5(4) embedded Runge–Kutta pair (rk_integrator.h).
// A multistep method must restart (order 1, a fresh step-size estimate) after every
// discontinuity of the right-hand side; the run has one at every 10 Hz command change and at
// fault onsets (the gust is continuous, gust_ramp.h). A one-step method has no history to lose.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/ode_system.h"
#include "app/plant_tolerances.h"

namespace b747::app {

enum class IntegrationMethod { bdf, adams, dopri5 };

struct IntegratorSettings {
  IntegrationMethod method = IntegrationMethod::bdf;
  double relative_tol = 1e-8;    // 0: every state is held to its absolute tolerance alone
  double absolute_tol = 1e-10;   // every state; the plant's times absolute_tol_scale if given
  std::optional<PlantToleranceScales> absolute_tol_scale;  // per kind of plant state (app::Flight)
  int max_order = 0;             // CVODE's highest order; 0: the method's own (Adams 12, BDF 5)
  double max_step_s = 0.0;       // 0: no limit beyond the tick's stop time
  int max_num_steps = 5000;      // per advance_to() call

  template <class V> void visit(V& v) {
    v.choice("method", method, {{"bdf", IntegrationMethod::bdf},
                                {"adams", IntegrationMethod::adams},
                                {"dopri5", IntegrationMethod::dopri5}});
    v.field("relative_tol", relative_tol, 0.0, 1e-2);
    v.field("absolute_tol", absolute_tol, 1e-16, 1.0);
    v.optional("absolute_tol_scale", absolute_tol_scale);
    v.optional("max_order", max_order, 0, 12);
    v.optional("max_step_s", max_step_s, 0.0, 10.0);
    v.optional("max_num_steps", max_num_steps, 10, 1000000);
  }
  template <class C> void check(C& c) const {
    if (method == IntegrationMethod::bdf && max_order > 5) c.fail("max_order", "BDF has orders 1 to 5");
  }
};

struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_failures = 0;  // CVODE's nonlinear solver; dopri5: failed right-hand sides
  long reinits = 0;
};

class IntegrationError : public std::runtime_error {
 public:
  IntegrationError(const std::string& what, double t_s) : std::runtime_error(what), t_s_(t_s) {}
  double time_s() const { return t_s_; }

 private:
  double t_s_;
};

class Integrator {
 public:
  virtual ~Integrator() = default;

  // Integrates to exactly t_s (a stop time, never overshot) and returns the state there.
  // Failures throw IntegrationError naming the time and the system's failure_reason().
  virtual const double* advance_to(double t_s) = 0;

  // Restarts at (t_s, x): after a discontinuity of the right-hand side or a jump of the state
  // (a fault that changes mass, a reset).
  virtual void reinit(double t_s, const double* x) = 0;

  virtual const double* state() const = 0;
  virtual double time_s() const = 0;
  virtual int size() const = 0;
  virtual IntegratorStats stats() const = 0;
};

// absolute_tols: one per state, or empty to use settings.absolute_tol for all.
std::unique_ptr<Integrator> make_integrator(OdeSystem& system, const IntegratorSettings& settings,
                                            double t0_s, const double* x0,
                                            const std::vector<double>& absolute_tols = {});

}  // namespace b747::app
