// A conventional autopilot for comparison with the fault-tolerant controllers (the GARTEUR
// benchmark autopilot flown in grey in the paper's Figs. 6 and 9): altitude select / hold through
// vertical speed and pitch attitude on the elevators, heading select through bank on the
// ailerons (flight spoilers assist at large commands), a washed-out yaw damper with sideslip
// turn coordination on the rudders, and an autothrottle on true airspeed through a common EPR.
// No stabiliser authority and no reconfiguration: under a fault it keeps doing the same thing.
//
// It sees only the seven Table 2 outputs and the references. Body rates are not measured: they
// come from band-limited derivatives of phi, theta, psi through the Euler kinematics. Runs at
// 10 Hz; step() does not allocate.
#pragma once

#include "control/baseline_filters.h"
#include "control/baseline_params.h"
#include "control/pid.h"

namespace b747::control {

// The outer loops can be bypassed to fly the inner attitude loops on their own (tests, and a
// pilot's pitch / bank hold); the scenario run flies altitude and heading select.
enum class BaselineVerticalMode { altitude, pitch };
enum class BaselineLateralMode { heading, bank };

struct BaselineInputs {
  // measured: the Table 2 outputs (psi continuous through ±180 deg; alpha is carried for
  // completeness, no loop of this autopilot uses it)
  double phi_rad = 0, theta_rad = 0, psi_rad = 0, V_tas_mps = 0, alpha_rad = 0, beta_rad = 0,
         h_m = 0;
  // references; the heading error is taken the short way round, so psi_ref may be wrapped or not
  double h_ref_m = 0, psi_ref_rad = 0, V_ref_mps = 0;
  BaselineVerticalMode vertical_mode = BaselineVerticalMode::altitude;
  double theta_ref_rad = 0;  // pitch mode only
  BaselineLateralMode lateral_mode = BaselineLateralMode::heading;
  double phi_ref_rad = 0;    // bank mode only
};

// Grouped surface commands. Signs: elevator trailing edge down (nose down) positive; aileron
// positive for a right roll (left ailerons trailing edge down, right ones up, by the same
// angle); roll_spoiler positive raises the right wing's flight spoilers, negative the left
// wing's, by its magnitude; rudder trailing edge left (nose left) positive.
struct BaselineCommands {
  double elevator_rad = 0, aileron_rad = 0, roll_spoiler_rad = 0, rudder_rad = 0, epr = 0;
};

// What the autopilot reads out of its loops besides the commands, for logs and tests.
struct BaselineStatus {
  double vertical_speed_cmd_mps = 0, vertical_speed_mps = 0;
  double theta_cmd_rad = 0, phi_cmd_rad = 0;
  double p_radps = 0, q_radps = 0, r_radps = 0;  // estimated body rates
};

class BaselineAutopilot {
 public:
  // trim: the grouped commands of the trimmed aircraft (spoilers retracted). The command limits
  // in params are absolute; step() returns increments from trim that keep trim + increment
  // inside them. Throws std::invalid_argument for a trim outside the limits.
  BaselineAutopilot(const BaselineParams& params, const BaselineCommands& trim);

  // Disengages: the next step() engages again from the aircraft's state then.
  void reset();

  // One 10 Hz step: the increments from trim to command for the next dt_s. The first step after
  // construction or reset() engages: the rate filters start at rest on the inputs and the pitch
  // command starts at the measured pitch, so engaging in trim does not move the surfaces.
  // Attitude references beyond the bank and pitch limits are clamped to them; the bank and the
  // vertical speed commands move at most at their rate limits.
  BaselineCommands step(const BaselineInputs& in, double dt_s);

  const BaselineStatus& status() const { return status_; }

 private:
  void engage(const BaselineInputs& in);
  double roll_spoiler(double aileron_total_rad) const;
  double pitch_command(const BaselineInputs& in, double h_dot_mps, double dt_s);

  BaselineParams params_;
  BaselineCommands trim_;
  double spoiler_deadband_rad_, spoiler_max_rad_;

  Pid vertical_speed_;  // vertical speed error -> pitch command (absolute)
  Pid pitch_;           // pitch error -> elevator increment
  Pid bank_;            // bank error -> aileron increment
  Pid speed_;           // airspeed error -> EPR increment
  double theta_min_rad_, theta_max_rad_, bank_max_rad_, bank_rate_max_radps_;
  double rudder_min_, rudder_max_;  // increment limits
  RateFilter phi_rate_, theta_rate_, psi_rate_, h_rate_;
  Washout yaw_rate_washout_;

  double h_dot_cmd_mps_ = 0.0;  // the rate-limited vertical speed command of the last step
  double phi_cmd_rad_ = 0.0;    // the rate-limited bank command of the last step
  bool engaged_ = false;
  BaselineStatus status_;
};

}  // namespace b747::control
