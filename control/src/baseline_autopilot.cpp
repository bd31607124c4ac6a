#include "control/baseline_autopilot.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace b747::control {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The loops pass the error as reference - measured with positive gains (the Pid itself is
// sign-agnostic); out_min/out_max are the increment limits that keep trim + increment inside the
// absolute limits.
PidGains increment_gains(double kp, double ki, double abs_min, double abs_max, double trim,
                         const char* what) {
  if (!(abs_min < trim && trim < abs_max))
    throw std::invalid_argument(std::string("BaselineAutopilot: trim ") + what +
                                " outside its command limits");
  return {.kp = kp, .ki = ki, .kd = 0.0, .out_min = abs_min - trim, .out_max = abs_max - trim};
}

}  // namespace

BaselineAutopilot::BaselineAutopilot(const BaselineParams& params, const BaselineCommands& trim)
    : params_(params),
      trim_(trim),
      spoiler_deadband_rad_(params.roll.spoiler_deadband_deg * kDeg),
      spoiler_max_rad_(params.roll.spoiler_max_deg * kDeg),
      vertical_speed_({.kp = params.pitch.vertical_speed_kp_rad_per_mps,
                       .ki = params.pitch.vertical_speed_ki_rad_per_m,
                       .kd = 0.0,
                       .out_min = params.pitch.theta_min_deg * kDeg,
                       .out_max = params.pitch.theta_max_deg * kDeg}),
      pitch_(increment_gains(params.pitch.theta_kp, params.pitch.theta_ki_per_s,
                             params.pitch.elevator_min_deg * kDeg, params.pitch.elevator_max_deg * kDeg,
                             trim.elevator_rad, "elevator")),
      bank_(increment_gains(params.roll.phi_kp, params.roll.phi_ki_per_s,
                            -params.roll.aileron_max_deg * kDeg, params.roll.aileron_max_deg * kDeg,
                            trim.aileron_rad, "aileron")),
      speed_(increment_gains(params.speed.kp_per_mps, params.speed.ki_per_m, params.speed.epr_min,
                             params.speed.epr_max, trim.epr, "EPR")),
      theta_min_rad_(params.pitch.theta_min_deg * kDeg),
      theta_max_rad_(params.pitch.theta_max_deg * kDeg),
      bank_max_rad_(params.roll.bank_max_deg * kDeg),
      bank_rate_max_radps_(params.roll.bank_rate_max_deg_s * kDeg),
      rudder_min_(-params.yaw.rudder_max_deg * kDeg - trim.rudder_rad),
      rudder_max_(params.yaw.rudder_max_deg * kDeg - trim.rudder_rad),
      phi_rate_(params.rates.attitude_tau_s),
      theta_rate_(params.rates.attitude_tau_s),
      psi_rate_(params.rates.attitude_tau_s),
      h_rate_(params.rates.altitude_tau_s),
      yaw_rate_washout_(params.yaw.washout_tau_s) {
  if (!(rudder_min_ < 0.0 && 0.0 < rudder_max_))
    throw std::invalid_argument("BaselineAutopilot: trim rudder outside its command limits");
  if (!(params.pitch.vertical_speed_ki_rad_per_m > 0.0))
    throw std::invalid_argument("BaselineAutopilot: the vertical speed loop needs an integral "
                                "to engage on the measured pitch");
}

void BaselineAutopilot::reset() { engaged_ = false; }

void BaselineAutopilot::engage(const BaselineInputs& in) {
  phi_rate_.reset(in.phi_rad);
  theta_rate_.reset(in.theta_rad);
  psi_rate_.reset(in.psi_rad);
  h_rate_.reset(in.h_m);
  yaw_rate_washout_.reset(0.0);
  // bumpless: the pitch command starts at the pitch the aircraft flies
  vertical_speed_.reset(in.theta_rad / params_.pitch.vertical_speed_ki_rad_per_m);
  pitch_.reset();
  bank_.reset();
  speed_.reset();
  phi_cmd_rad_ = std::clamp(in.phi_rad, -bank_max_rad_, bank_max_rad_);
  h_dot_cmd_mps_ = 0.0;  // engaged in level flight or not, the command starts from holding
  engaged_ = true;
}

double BaselineAutopilot::roll_spoiler(double aileron_total_rad) const {
  const double beyond = std::max(0.0, std::abs(aileron_total_rad) - spoiler_deadband_rad_);
  const double magnitude = std::min(spoiler_max_rad_, params_.roll.spoiler_gearing * beyond);
  return std::copysign(magnitude, aileron_total_rad);
}

// Altitude select: the altitude error asks for a vertical speed within the climb and descent
// limits, and the vertical speed error for a pitch attitude. In pitch mode the reference is
// flown directly and the vertical speed integrator follows it, so altitude mode resumes from it.
double BaselineAutopilot::pitch_command(const BaselineInputs& in, double h_dot_mps, double dt_s) {
  if (in.vertical_mode == BaselineVerticalMode::pitch) {
    const double theta_cmd = std::clamp(in.theta_ref_rad, theta_min_rad_, theta_max_rad_);
    vertical_speed_.reset(theta_cmd / params_.pitch.vertical_speed_ki_rad_per_m);
    h_dot_cmd_mps_ = status_.vertical_speed_cmd_mps = h_dot_mps;
    return theta_cmd;
  }
  const double wanted = std::clamp(params_.pitch.altitude_gain_per_s * (in.h_ref_m - in.h_m),
                                   -params_.pitch.descent_rate_max_mps,
                                   params_.pitch.climb_rate_max_mps);
  const double max_change = params_.pitch.vertical_accel_max_mps2 * dt_s;
  h_dot_cmd_mps_ += std::clamp(wanted - h_dot_cmd_mps_, -max_change, max_change);
  const double h_dot_cmd = h_dot_cmd_mps_;
  // the pitch a new flight path needs is fed forward (gamma = h_dot / V), so the integrator only
  // trims what is left; and a banked aircraft needs more lift: pitch up by k (1/cos phi - 1),
  // phi capped well short of 90 deg
  const double path_pitch = params_.pitch.flight_path_feedforward * h_dot_cmd / std::max(in.V_tas_mps, 1.0);
  const double bank_for_lift = std::min(std::abs(in.phi_rad), 60.0 * kDeg);
  const double turn_pitch = params_.pitch.turn_pitch_gain * (1.0 / std::cos(bank_for_lift) - 1.0);
  status_.vertical_speed_cmd_mps = h_dot_cmd;
  return vertical_speed_.step(h_dot_cmd - h_dot_mps, dt_s, path_pitch + turn_pitch);
}

BaselineCommands BaselineAutopilot::step(const BaselineInputs& in, double dt_s) {
  if (!engaged_) engage(in);

  // Body rates from the Euler angle rates (the inverse of the Euler kinematics).
  const double phi_dot = phi_rate_.step(in.phi_rad, dt_s);
  const double theta_dot = theta_rate_.step(in.theta_rad, dt_s);
  const double psi_dot = psi_rate_.step(in.psi_rad, dt_s);
  const double h_dot = h_rate_.step(in.h_m, dt_s);
  const double sin_phi = std::sin(in.phi_rad), cos_phi = std::cos(in.phi_rad);
  const double sin_theta = std::sin(in.theta_rad), cos_theta = std::cos(in.theta_rad);
  const double p = phi_dot - psi_dot * sin_theta;
  const double q = theta_dot * cos_phi + psi_dot * cos_theta * sin_phi;
  const double r = psi_dot * cos_theta * cos_phi - theta_dot * sin_phi;
  const double r_washed_out = yaw_rate_washout_.step(r, dt_s);

  BaselineCommands u;

  // Speed: common EPR on the airspeed error.
  u.epr = speed_.step(in.V_ref_mps - in.V_tas_mps, dt_s);

  // Pitch: the elevator's trailing edge down pitches the nose down, so a pitch above its command
  // and a nose-up rate both call for positive elevator; so does more thrust, whose line passes
  // below the centre of gravity.
  const double theta_cmd = pitch_command(in, h_dot, dt_s);
  u.elevator_rad = pitch_.step(in.theta_rad - theta_cmd, dt_s,
                               params_.pitch.pitch_rate_gain_s * q +
                                   params_.pitch.thrust_pitch_compensation_rad * u.epr);

  // Roll: heading -> bank -> ailerons. The heading error is taken the short way round.
  const double heading_error = std::remainder(in.psi_ref_rad - in.psi_rad, 2.0 * std::numbers::pi);
  const double phi_wanted = in.lateral_mode == BaselineLateralMode::bank
                                ? in.phi_ref_rad
                                : params_.roll.heading_kp * heading_error;
  const double max_change = bank_rate_max_radps_ * dt_s;
  phi_cmd_rad_ += std::clamp(std::clamp(phi_wanted, -bank_max_rad_, bank_max_rad_) - phi_cmd_rad_,
                             -max_change, max_change);
  const double phi_cmd = phi_cmd_rad_;
  u.aileron_rad = bank_.step(phi_cmd - in.phi_rad, dt_s, -params_.roll.roll_rate_gain_s * p);
  u.roll_spoiler_rad = roll_spoiler(trim_.aileron_rad + u.aileron_rad);

  // Yaw: rudder trailing edge left yaws the nose left, so positive rudder opposes a nose-right
  // rate; a positive sideslip (wind from the right) wants the nose right: negative rudder.
  u.rudder_rad = std::clamp(params_.yaw.yaw_rate_gain_s * r_washed_out -
                                params_.yaw.sideslip_gain * in.beta_rad,
                            rudder_min_, rudder_max_);

  status_.vertical_speed_mps = h_dot;
  status_.theta_cmd_rad = theta_cmd;
  status_.phi_cmd_rad = phi_cmd;
  status_.p_radps = p;
  status_.q_radps = q;
  status_.r_radps = r;
  return u;
}

}  // namespace b747::control
