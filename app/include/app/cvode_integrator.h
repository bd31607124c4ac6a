// The one owner of SUNDIALS CVODE memory (RAII). It integrates an OdeSystem from tick to tick
// with a stop time at each tick, so no step crosses a tick where the held inputs may jump, and
// it re-initialises at known discontinuities. Every SUNDIALS return code is checked; a failure
// becomes an IntegrationError naming the flag, the time and the system's reason. Methods bdf
// (dense Newton) and adams (fixed-point iteration).
#pragma once

#include <memory>
#include <vector>

#include "app/integrator.h"

namespace b747::app {

class CvodeIntegrator final : public Integrator {
 public:
  // absolute_tols: one per state, or empty to use settings.absolute_tol for all.
  CvodeIntegrator(OdeSystem& system, const IntegratorSettings& settings, double t0_s,
                  const double* x0, const std::vector<double>& absolute_tols = {});
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  const double* advance_to(double t_s) override;
  void reinit(double t_s, const double* x) override;
  const double* state() const override;
  double time_s() const override { return t_s_; }
  int size() const override { return n_; }
  IntegratorStats stats() const override;

 private:
  struct Sundials;
  std::unique_ptr<Sundials> s_;
  OdeSystem& system_;
  int n_;
  double t_s_;
  IntegratorStats before_reinits_;  // CVodeReInit zeroes CVODE's own counters
};

}  // namespace b747::app
