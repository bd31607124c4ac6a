// A continuous-time system x' = f(t, x) as the integrator sees it. The plant is one; the tests
// use small analytic ones. Inputs are set by the system itself between ticks: held (the plant's
// commands, a jump at a change) or continuous in t (the plant's gust ramp).
#pragma once

namespace b747::app {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;

  virtual int size() const = 0;

  // Writes f(t, x) into xdot. Returns 0 on success, > 0 for a recoverable failure (CVODE retries
  // with a smaller step: NaN, a query outside the model's envelope), < 0 for an unrecoverable one.
  // Must not throw: it is called from C.
  virtual int derivatives(double t, const double* x, double* xdot) noexcept = 0;

  // Why the last non-zero return happened, for the error message of the run.
  virtual const char* failure_reason() const noexcept { return "right-hand side failed"; }
};

}  // namespace b747::app
