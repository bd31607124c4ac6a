// The two first-order filters of the baseline autopilot, discretised with Tustin's rule at the
// autopilot's sample time. The autopilot measures no body rates (paper Table 2), so it derives
// them from the attitude angles with a band-limited derivative and washes the yaw rate out
// before the yaw damper.
#pragma once

namespace b747::control {

// y = x · s / (tau s + 1): the derivative of x, rolled off above 1/tau so that 10 Hz sensor
// noise is not amplified without bound (high-frequency gain 1/tau).
class RateFilter {
 public:
  explicit RateFilter(double tau_s);

  // Starts from x held at x0 for ever: the rate is zero.
  void reset(double x0);
  double step(double x, double dt_s);
  double value() const { return y_; }

 private:
  double tau_s_;
  double previous_x_ = 0.0;
  double y_ = 0.0;
};

// y = x · tau s / (tau s + 1): passes changes of x and decays a constant x to zero with the
// time constant tau, so a yaw damper opposes the Dutch roll but not the steady rate of a turn.
class Washout {
 public:
  explicit Washout(double tau_s);

  void reset(double x0);
  double step(double x, double dt_s);
  double value() const { return y_; }

 private:
  RateFilter rate_;
  double tau_s_;
  double y_ = 0.0;
};

}  // namespace b747::control
