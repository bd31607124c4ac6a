#include "control/pid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace b747::control {

Pid::Pid(PidGains gains) : gains_(gains) {
  if (!(gains_.out_min < gains_.out_max)) throw std::invalid_argument("Pid: out_min >= out_max");
  if (!(gains_.derivative_filter_s >= 0.0)) throw std::invalid_argument("Pid: derivative_filter_s < 0");
}

void Pid::reset(double integral) {
  integral_ = integral;
  previous_error_ = 0.0;
  derivative_ = 0.0;
  has_previous_ = false;
  saturated_ = false;
}

double Pid::step(double error, double dt_s, double feedforward) {
  const double difference = has_previous_ ? (error - previous_error_) / dt_s : 0.0;
  derivative_ = gains_.derivative_filter_s > 0.0
                    ? difference + (derivative_ - difference) * std::exp(-dt_s / gains_.derivative_filter_s)
                    : difference;
  previous_error_ = error;
  has_previous_ = true;

  const double candidate_integral = integral_ + error * dt_s;
  const double unclamped = gains_.kp * error + gains_.ki * candidate_integral +
                           gains_.kd * derivative_ + feedforward;
  const double out = std::clamp(unclamped, gains_.out_min, gains_.out_max);
  saturated_ = out != unclamped;
  // integrate only when that does not push the output further past its limit
  const bool winding_up = saturated_ && ((unclamped > out) == (gains_.ki * error > 0.0));
  const bool outside_band = gains_.integration_band > 0.0 && std::abs(error) > gains_.integration_band;
  if (!winding_up && !outside_band) integral_ = candidate_integral;
  return out;
}

}  // namespace b747::control
