#include "control/baseline_filters.h"

#include <stdexcept>

namespace b747::control {

RateFilter::RateFilter(double tau_s) : tau_s_(tau_s) {
  if (!(tau_s_ > 0.0)) throw std::invalid_argument("RateFilter: tau_s must be positive");
}

void RateFilter::reset(double x0) {
  previous_x_ = x0;
  y_ = 0.0;
}

double RateFilter::step(double x, double dt_s) {
  // Tustin: s -> (2/T)(z-1)/(z+1) in s/(tau s + 1)
  y_ = ((2.0 * tau_s_ - dt_s) * y_ + 2.0 * (x - previous_x_)) / (2.0 * tau_s_ + dt_s);
  previous_x_ = x;
  return y_;
}

Washout::Washout(double tau_s) : rate_(tau_s), tau_s_(tau_s) {}

void Washout::reset(double x0) {
  rate_.reset(x0);
  y_ = 0.0;
}

double Washout::step(double x, double dt_s) {
  y_ = tau_s_ * rate_.step(x, dt_s);
  return y_;
}

}  // namespace b747::control
