#include "fdi/chi_square.h"

#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/SpecialFunctions>

namespace b747::fdi {

double chi_square_cdf(double x, double dof) {
  if (x <= 0) return 0;
  return Eigen::numext::igamma(0.5 * dof, 0.5 * x);
}

double chi_square_quantile(double probability, double dof) {
  if (!(probability > 0 && probability < 1) || !(dof > 0)) {
    throw std::invalid_argument("chi_square_quantile: need 0 < probability < 1 and dof > 0");
  }
  double lo = 0, hi = dof + 10;
  while (chi_square_cdf(hi, dof) < probability) hi *= 2;
  while (hi - lo > 1e-12 * hi) {
    const double mid = 0.5 * (lo + hi);
    (chi_square_cdf(mid, dof) < probability ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace b747::fdi
