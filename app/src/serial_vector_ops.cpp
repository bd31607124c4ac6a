#include "app/serial_vector_ops.h"

#include <nvector/nvector_serial.h>

#include <cmath>

// The library's operations are a·x + b·y, not fused multiply-adds; keep them so on any target.
#pragma GCC optimize("fp-contract=off")

namespace b747::app {
namespace {

using Index = sunindextype;

Index size(N_Vector v) { return NV_LENGTH_S(v); }
double* data(N_Vector v) { return NV_DATA_S(v); }

// z = a·x + b·y with the serial vector's special cases: they round differently from the general
// form (c·(x + y) is not c·x + c·y), so each one is kept.
void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const Index n = size(x);
  double* zd = data(z);
  if (b == 1.0 && z == y) {  // y += a·x
    const double* xd = data(x);
    if (a == 1.0)
      for (Index i = 0; i < n; ++i) zd[i] += xd[i];
    else if (a == -1.0)
      for (Index i = 0; i < n; ++i) zd[i] -= xd[i];
    else
      for (Index i = 0; i < n; ++i) zd[i] += a * xd[i];
    return;
  }
  if (a == 1.0 && z == x) {
    linear_sum(b, y, 1.0, x, x);
    return;
  }
  const double* xd = data(x);
  const double* yd = data(y);
  if (a == 1.0 && b == 1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
  } else if (a == 1.0 && b == -1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = xd[i] - yd[i];
  } else if (a == -1.0 && b == 1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = yd[i] - xd[i];
  } else if (a == 1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = (b * yd[i]) + xd[i];
  } else if (b == 1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = (a * xd[i]) + yd[i];
  } else if (a == -1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = (b * yd[i]) - xd[i];
  } else if (b == -1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = (a * xd[i]) - yd[i];
  } else if (a == b) {
    for (Index i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (a == -b) {
    for (Index i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (Index i = 0; i < n; ++i) zd[i] = (a * xd[i]) + (b * yd[i]);
  }
}

void constant(double c, N_Vector z) {
  double* zd = data(z);
  for (Index i = 0, n = size(z); i < n; ++i) zd[i] = c;
}

void product(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for (Index i = 0, n = size(x); i < n; ++i) zd[i] = xd[i] * yd[i];
}

void quotient(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for (Index i = 0, n = size(x); i < n; ++i) zd[i] = xd[i] / yd[i];
}

void scale(double c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  const Index n = size(x);
  if (z == x)
    for (Index i = 0; i < n; ++i) zd[i] *= c;
  else if (c == 1.0)
    for (Index i = 0; i < n; ++i) zd[i] = xd[i];
  else if (c == -1.0)
    for (Index i = 0; i < n; ++i) zd[i] = -xd[i];
  else
    for (Index i = 0; i < n; ++i) zd[i] = c * xd[i];
}

void absolute(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (Index i = 0, n = size(x); i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (Index i = 0, n = size(x); i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_constant(N_Vector x, double b, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (Index i = 0, n = size(x); i < n; ++i) zd[i] = xd[i] + b;
}

double dot(N_Vector x, N_Vector y) {
  const double *xd = data(x), *yd = data(y);
  double sum = 0.0;
  for (Index i = 0, n = size(x); i < n; ++i) sum += xd[i] * yd[i];
  return sum;
}

double max_norm(N_Vector x) {
  const double* xd = data(x);
  double max = 0.0;
  for (Index i = 0, n = size(x); i < n; ++i)
    if (std::fabs(xd[i]) > max) max = std::fabs(xd[i]);
  return max;
}

// CVODE takes this norm several times per step (error test, convergence test, order selection):
// four independent partial sums in a fixed order, instead of one chain of additions, give the
// same result every run and are some three times faster for 43 states.
double weighted_square_sum(N_Vector x, N_Vector w) {
  const double *xd = data(x), *wd = data(w);
  const Index n = size(x);
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  Index i = 0;
  for (; i + 4 <= n; i += 4)
    for (Index k = 0; k < 4; ++k) {
      const double v = xd[i + k] * wd[i + k];
      s[k] += v * v;
    }
  for (; i < n; ++i) {
    const double v = xd[i] * wd[i];
    s[0] += v * v;
  }
  return (s[0] + s[1]) + (s[2] + s[3]);
}

double weighted_rms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(size(x)));
}

double masked_weighted_square_sum(N_Vector x, N_Vector w, N_Vector id) {
  const double *xd = data(x), *wd = data(w), *idd = data(id);
  double sum = 0.0;
  for (Index i = 0, n = size(x); i < n; ++i)
    if (idd[i] > 0.0) {
      const double v = xd[i] * wd[i];
      sum += v * v;
    }
  return sum;
}

double masked_weighted_rms_norm(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(masked_weighted_square_sum(x, w, id) / static_cast<double>(size(x)));
}

double minimum(N_Vector x) {
  const double* xd = data(x);
  double min = xd[0];
  for (Index i = 1, n = size(x); i < n; ++i)
    if (xd[i] < min) min = xd[i];
  return min;
}

double weighted_l2_norm(N_Vector x, N_Vector w) {
  const double *xd = data(x), *wd = data(w);
  double sum = 0.0;
  for (Index i = 0, n = size(x); i < n; ++i) {
    const double v = xd[i] * wd[i];
    sum += v * v;
  }
  return std::sqrt(sum);
}

double l1_norm(N_Vector x) {
  const double* xd = data(x);
  double sum = 0.0;
  for (Index i = 0, n = size(x); i < n; ++i) sum += std::fabs(xd[i]);
  return sum;
}

void compare(double c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (Index i = 0, n = size(x); i < n; ++i) zd[i] = std::fabs(xd[i]) >= c ? 1.0 : 0.0;
}

sunbooleantype inverse_test(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  sunbooleantype no_zero = SUNTRUE;
  for (Index i = 0, n = size(x); i < n; ++i) {
    if (xd[i] == 0.0)
      no_zero = SUNFALSE;
    else
      zd[i] = 1.0 / xd[i];
  }
  return no_zero;
}

sunbooleantype constraint_mask(N_Vector c, N_Vector x, N_Vector m) {
  const double *cd = data(c), *xd = data(x);
  double* md = data(m);
  bool violated = false;
  for (Index i = 0, n = size(x); i < n; ++i) {
    md[i] = 0.0;
    if (cd[i] == 0.0) continue;
    if ((std::fabs(cd[i]) > 1.5 && xd[i] * cd[i] <= 0.0) || (std::fabs(cd[i]) > 0.5 && xd[i] * cd[i] < 0.0)) {
      md[i] = 1.0;
      violated = true;
    }
  }
  return violated ? SUNFALSE : SUNTRUE;
}

double min_quotient(N_Vector num, N_Vector denom) {
  const double *nd = data(num), *dd = data(denom);
  bool first = true;
  double min = SUN_BIG_REAL;
  for (Index i = 0, n = size(num); i < n; ++i) {
    if (dd[i] == 0.0) continue;
    const double q = nd[i] / dd[i];
    min = first ? q : (min < q ? min : q);  // the library's SUNMIN, NaN and signed zeros included
    first = false;
  }
  return min;
}

}  // namespace

void install_compiled_vector_ops(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = quotient;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvdotprod = ops->nvdotprodlocal = dot;
  ops->nvmaxnorm = ops->nvmaxnormlocal = max_norm;
  ops->nvwrmsnorm = weighted_rms_norm;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvwrmsnormmask = masked_weighted_rms_norm;
  ops->nvwsqrsummasklocal = masked_weighted_square_sum;
  ops->nvmin = ops->nvminlocal = minimum;
  ops->nvwl2norm = weighted_l2_norm;
  ops->nvl1norm = ops->nvl1normlocal = l1_norm;
  ops->nvcompare = compare;
  ops->nvinvtest = ops->nvinvtestlocal = inverse_test;
  ops->nvconstrmask = ops->nvconstrmasklocal = constraint_mask;
  ops->nvminquotient = ops->nvminquotientlocal = min_quotient;
}

}  // namespace b747::app
