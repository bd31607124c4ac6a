// The one owner of SUNDIALS CVODE memory (RAII). It integrates an OdeSystem from tick to tick
// with a stop time at each tick, so no step crosses a tick where the held inputs may jump, and
// it re-initialises at known discontinuities. Every SUNDIALS return code is checked; a failure
// becomes an IntegrationError naming the flag, the time and the system's reason.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/ode_system.h"

namespace b747::app {

enum class IntegrationMethod { bdf, adams };

struct IntegratorSettings {
  IntegrationMethod method = IntegrationMethod::bdf;
  double relative_tol = 1e-8;
  double absolute_tol = 1e-10;   // used for every state without its own entry
  double max_step_s = 0.0;       // 0: no limit beyond the tick's stop time
  int max_num_steps = 5000;      // per advance_to() call

  template <class V> void visit(V& v) {
    v.choice("method", method, {{"bdf", IntegrationMethod::bdf}, {"adams", IntegrationMethod::adams}});
    v.field("relative_tol", relative_tol, 1e-14, 1e-2);
    v.field("absolute_tol", absolute_tol, 1e-16, 1.0);
    v.optional("max_step_s", max_step_s, 0.0, 10.0);
    v.optional("max_num_steps", max_num_steps, 10, 1000000);
  }
};

struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_failures = 0;
  long reinits = 0;
};

class IntegrationError : public std::runtime_error {
 public:
  IntegrationError(const std::string& what, double t_s) : std::runtime_error(what), t_s_(t_s) {}
  double time_s() const { return t_s_; }

 private:
  double t_s_;
};

class CvodeIntegrator {
 public:
  // absolute_tols: one per state, or empty to use settings.absolute_tol for all.
  CvodeIntegrator(OdeSystem& system, const IntegratorSettings& settings, double t0_s,
                  const double* x0, const std::vector<double>& absolute_tols = {});
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Integrates to exactly t_s (a stop time, never overshot) and returns the state there.
  const double* advance_to(double t_s);

  // Restarts the method at (t_s, x): after a discontinuity of the right-hand side or a jump of
  // the state (a fault that changes mass, a reset).
  void reinit(double t_s, const double* x);

  const double* state() const;
  double time_s() const { return t_s_; }
  int size() const { return n_; }
  IntegratorStats stats() const;

 private:
  struct Sundials;
  std::unique_ptr<Sundials> s_;
  OdeSystem& system_;
  int n_;
  double t_s_;
  IntegratorStats before_reinits_;  // CVodeReInit zeroes CVODE's own counters
};

}  // namespace b747::app
