#include "app/rk_integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace b747::app {
namespace {

// Dormand & Prince (1980), RK5(4)7M: nodes, coefficients, 5th-order weights (= the last row)
// and the differences of the 5th- and 4th-order weights that estimate the local error.
constexpr double c[7] = {0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0};
constexpr double a[7][6] = {
    {},
    {1.0 / 5.0},
    {3.0 / 40.0, 9.0 / 40.0},
    {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0},
    {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
    {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0},
    {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0}};
constexpr double e[7] = {71.0 / 57600.0,  0.0, -71.0 / 16695.0, 71.0 / 1920.0,
                         -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0};

// Step-size control (Hairer et al. II.4): safety factor and the bounds of one change.
constexpr double kSafety = 0.9, kMinFactor = 0.2, kMaxFactor = 5.0;
constexpr double kFailedRhsFactor = 0.25;  // after a recoverable right-hand-side failure

}  // namespace

DormandPrinceIntegrator::DormandPrinceIntegrator(OdeSystem& system, const IntegratorSettings& settings,
                                                 double t0_s, const double* x0,
                                                 const std::vector<double>& absolute_tols)
    : system_(system), settings_(settings), n_(system.size()), t_s_(t0_s) {
  if (!absolute_tols.empty() && static_cast<int>(absolute_tols.size()) != n_)
    throw std::invalid_argument("DormandPrinceIntegrator: one absolute tolerance per state expected");
  const auto n = static_cast<std::size_t>(n_);
  x_.assign(x0, x0 + n);
  x_new_.resize(n);
  stage_x_.resize(n);
  absolute_tols_ = absolute_tols.empty() ? std::vector<double>(n, settings.absolute_tol) : absolute_tols;
  k_.resize(kStages * n);
}

void DormandPrinceIntegrator::reinit(double t_s, const double* x) {
  std::copy(x, x + n_, x_.begin());
  t_s_ = t_s;
  first_stage_valid_ = false;  // the inputs changed: f(t, x) must be evaluated afresh
  ++stats_.reinits;
}

bool DormandPrinceIntegrator::evaluate(int stage, double t, const double* x) {
  ++stats_.rhs_evaluations;
  const int flag = system_.derivatives(t, x, k(stage));
  if (flag == 0) return true;
  if (flag > 0) {
    ++stats_.nonlinear_failures;
    return false;
  }
  std::ostringstream msg;
  msg << "Dormand-Prince: unrecoverable right-hand-side failure at t = " << t << " s ("
      << system_.failure_reason() << ")";
  throw IntegrationError(msg.str(), t);
}

bool DormandPrinceIntegrator::attempt(double h, bool last_step, double t_end_s) {
  const std::size_t n = x_.size();
  if (!first_stage_valid_) {
    if (!evaluate(0, t_s_, x_.data())) return false;
    first_stage_valid_ = true;
  }
  for (int s = 1; s < kStages; ++s) {
    double* target = s == kStages - 1 ? x_new_.data() : stage_x_.data();
    for (std::size_t i = 0; i < n; ++i) {
      double sum = 0.0;
      for (int j = 0; j < s; ++j) sum += a[s][j] * k_[static_cast<std::size_t>(j) * n + i];
      target[i] = x_[i] + h * sum;
    }
    const double t_stage = last_step && c[s] == 1.0 ? t_end_s : t_s_ + c[s] * h;
    if (!evaluate(s, t_stage, target)) return false;
  }
  double sum_squares = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double error = 0.0;
    for (int j = 0; j < kStages; ++j) error += e[j] * k_[static_cast<std::size_t>(j) * n + i];
    const double scale =
        absolute_tols_[i] + settings_.relative_tol * std::max(std::abs(x_[i]), std::abs(x_new_[i]));
    const double ratio = h * error / scale;
    sum_squares += ratio * ratio;
  }
  const double error_norm = std::sqrt(sum_squares / static_cast<double>(n));
  if (!(error_norm <= 1.0)) {  // also a NaN norm: reject
    ++stats_.error_test_failures;
    const double factor = std::isfinite(error_norm)
                              ? std::max(kMinFactor, kSafety * std::pow(error_norm, -0.2))
                              : kMinFactor;
    h_s_ = h * std::min(factor, 1.0);
    return false;
  }
  ++stats_.steps;
  const double factor =
      error_norm == 0.0 ? kMaxFactor : std::clamp(kSafety * std::pow(error_norm, -0.2), kMinFactor, kMaxFactor);
  h_s_ = h * factor;
  x_.swap(x_new_);
  // first same as last: the 7th stage was f(t + h, x_new) with the same inputs
  std::copy(k(kStages - 1), k(kStages - 1) + n, k(0));
  t_s_ = last_step ? t_end_s : t_s_ + h;
  return true;
}

const double* DormandPrinceIntegrator::advance_to(double t_s) {
  if (!(t_s >= t_s_)) throw std::invalid_argument("DormandPrinceIntegrator: time must not go back");
  if (h_s_ <= 0.0) h_s_ = t_s - t_s_;  // the first interval; the error test corrects it
  if (settings_.max_step_s > 0.0) h_s_ = std::min(h_s_, settings_.max_step_s);
  int attempts = 0;
  while (t_s_ < t_s) {
    if (++attempts > settings_.max_num_steps) {
      std::ostringstream msg;
      msg << "Dormand-Prince: more than " << settings_.max_num_steps << " step attempts before t = "
          << t_s << " s, at t = " << t_s_ << " s (" << system_.failure_reason() << ")";
      throw IntegrationError(msg.str(), t_s_);
    }
    const double remaining = t_s - t_s_;
    const double steps_left = std::ceil(remaining / h_s_ * (1.0 - 1e-12));
    const bool last_step = steps_left <= 1.0;
    const double h = last_step ? remaining : remaining / steps_left;
    if (h <= 16.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t_s_))) {
      std::ostringstream msg;
      msg << "Dormand-Prince: step size underflow at t = " << t_s_ << " s (" << system_.failure_reason() << ")";
      throw IntegrationError(msg.str(), t_s_);
    }
    const long failed_rhs = stats_.nonlinear_failures;
    if (!attempt(h, last_step, t_s)) {
      if (stats_.nonlinear_failures != failed_rhs) h_s_ = h * kFailedRhsFactor;
      continue;
    }
    if (settings_.max_step_s > 0.0) h_s_ = std::min(h_s_, settings_.max_step_s);
  }
  return x_.data();
}

}  // namespace b747::app
