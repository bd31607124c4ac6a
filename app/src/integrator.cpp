#include "app/integrator.h"

#include "app/cvode_integrator.h"
#include "app/rk_integrator.h"

namespace b747::app {

std::unique_ptr<Integrator> make_integrator(OdeSystem& system, const IntegratorSettings& settings,
                                            double t0_s, const double* x0,
                                            const std::vector<double>& absolute_tols) {
  if (settings.method == IntegrationMethod::dopri5)
    return std::make_unique<DormandPrinceIntegrator>(system, settings, t0_s, x0, absolute_tols);
  return std::make_unique<CvodeIntegrator>(system, settings, t0_s, x0, absolute_tols);
}

}  // namespace b747::app
