// One PID channel of the outer loop (paper eqs. 1-2): u = P e + I ∫e dt + D de/dt (+ feedforward),
// with an output limit and anti-windup by conditional integration: the integrator stops while
// the output is saturated and the error would drive it further into the limit, and, if an
// integration band is set, while |e| exceeds it: a large transient (the capture of a new
// altitude) then leaves the integrator to the steady error it exists for.
// de/dt is the backward difference, optionally low-passed (first order, exact for a held
// input): the difference of a noisy measurement is its noise divided by the sample time.
#pragma once

namespace b747::control {

struct PidGains {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double out_min = -1.0;
  double out_max = 1.0;
  double integration_band = 0.0;  // integrate only while |e| <= band; 0 = always
  double derivative_filter_s = 0.0;  // time constant of a low-pass on de/dt; 0 = none
};

class Pid {
 public:
  explicit Pid(PidGains gains);

  // Clears the integrator and the derivative memory; the first step after a reset uses no D term.
  void reset(double integral = 0.0);

  // Advances by dt_s with error e = measured - reference (the paper's sign) and an additive
  // feedforward (the α term of eq. 1); returns the limited output.
  double step(double error, double dt_s, double feedforward = 0.0);

  double integral() const { return integral_; }
  bool saturated() const { return saturated_; }
  const PidGains& gains() const { return gains_; }

 private:
  PidGains gains_;
  double integral_ = 0.0;
  double previous_error_ = 0.0;
  double derivative_ = 0.0;
  bool has_previous_ = false;
  bool saturated_ = false;
};

}  // namespace b747::control
