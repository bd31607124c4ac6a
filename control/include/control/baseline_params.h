// Parameters of the conventional (baseline) autopilot, read from config/baseline_autopilot.yaml
// through the configuration protocol (docs/config-reader.md). Every gain is required: the file
// carries each value with the reason it was chosen (docs/baseline-autopilot.md). Limits are
// degrees (keys ending in _deg; BaselineAutopilot converts them once); gains are SI, and a gain
// between two angles is rad/rad = deg/deg.
#pragma once

namespace b747::control {

// Altitude select / hold -> vertical speed -> pitch attitude -> elevators.
struct BaselinePitchParams {
  double altitude_gain_per_s = 0;          // climb rate command per metre of altitude error
  double climb_rate_max_mps = 0;           // vertical speed command limits
  double descent_rate_max_mps = 0;
  double vertical_accel_max_mps2 = 0;      // how fast the vertical speed command may move
  double vertical_speed_kp_rad_per_mps = 0;  // pitch command per m/s of vertical speed error
  double vertical_speed_ki_rad_per_m = 0;
  double flight_path_feedforward = 0;      // pitch command += k * h_dot_cmd / V (the path angle)
  double turn_pitch_gain = 0;              // extra pitch command theta_c += k (1/cos phi - 1)
  double theta_min_deg = 0, theta_max_deg = 0;
  double theta_kp = 0;                     // elevator per pitch error, rad/rad
  double theta_ki_per_s = 0;
  double pitch_rate_gain_s = 0;            // elevator per rad/s of estimated pitch rate q
  double thrust_pitch_compensation_rad = 0;  // elevator per EPR of autothrottle command
  double elevator_min_deg = 0, elevator_max_deg = 0;  // absolute surface command limits

  template <class V> void visit(V& v) {
    v.field("altitude_gain_per_s", altitude_gain_per_s, 0.0, 2.0);
    v.field("climb_rate_max_mps", climb_rate_max_mps, 0.1, 30.0);
    v.field("descent_rate_max_mps", descent_rate_max_mps, 0.1, 30.0);
    v.field("vertical_accel_max_mps2", vertical_accel_max_mps2, 0.01, 10.0);
    v.field("vertical_speed_kp_rad_per_mps", vertical_speed_kp_rad_per_mps, 0.0, 1.0);
    v.field("vertical_speed_ki_rad_per_m", vertical_speed_ki_rad_per_m, 1e-6, 1.0);  // > 0: engagement
    v.field("flight_path_feedforward", flight_path_feedforward, 0.0, 2.0);
    v.field("turn_pitch_gain", turn_pitch_gain, 0.0, 2.0);
    v.field("theta_min_deg", theta_min_deg, -30.0, 0.0);
    v.field("theta_max_deg", theta_max_deg, 0.0, 30.0);
    v.field("theta_kp", theta_kp, 0.0, 50.0);
    v.field("theta_ki_per_s", theta_ki_per_s, 0.0, 50.0);
    v.field("pitch_rate_gain_s", pitch_rate_gain_s, 0.0, 50.0);
    v.field("thrust_pitch_compensation_rad", thrust_pitch_compensation_rad, -2.0, 2.0);
    v.field("elevator_min_deg", elevator_min_deg, -30.0, 0.0);
    v.field("elevator_max_deg", elevator_max_deg, 0.0, 30.0);
  }
};

// Heading select -> bank -> ailerons (with flight-spoiler assist).
struct BaselineRollParams {
  double heading_kp = 0;                   // bank command per heading error, rad/rad
  double bank_max_deg = 0;                 // bank command limit, both ways
  double bank_rate_max_deg_s = 0;          // how fast the bank command may move
  double phi_kp = 0;                       // aileron per bank error, rad/rad
  double phi_ki_per_s = 0;
  double roll_rate_gain_s = 0;             // aileron per rad/s of estimated roll rate p
  double aileron_max_deg = 0;              // antisymmetric aileron command limit, both ways
  double spoiler_deadband_deg = 0;         // aileron command the spoilers start after
  double spoiler_gearing = 0;              // spoiler per aileron beyond the deadband, rad/rad
  double spoiler_max_deg = 0;

  template <class V> void visit(V& v) {
    v.field("heading_kp", heading_kp, 0.0, 10.0);
    v.field("bank_max_deg", bank_max_deg, 1.0, 45.0);
    v.field("bank_rate_max_deg_s", bank_rate_max_deg_s, 0.1, 30.0);
    v.field("phi_kp", phi_kp, 0.0, 50.0);
    v.field("phi_ki_per_s", phi_ki_per_s, 0.0, 50.0);
    v.field("roll_rate_gain_s", roll_rate_gain_s, 0.0, 50.0);
    v.field("aileron_max_deg", aileron_max_deg, 0.1, 30.0);
    v.field("spoiler_deadband_deg", spoiler_deadband_deg, 0.0, 30.0);
    v.field("spoiler_gearing", spoiler_gearing, 0.0, 20.0);
    v.field("spoiler_max_deg", spoiler_max_deg, 0.0, 60.0);
  }
};

// Yaw damper (washed-out yaw rate) and turn coordination (sideslip) -> rudders.
struct BaselineYawParams {
  double yaw_rate_gain_s = 0;              // rudder per rad/s of washed-out yaw rate r
  double washout_tau_s = 0;
  double sideslip_gain = 0;                // rudder per rad of sideslip, rad/rad
  double rudder_max_deg = 0;               // rudder command limit, both ways

  template <class V> void visit(V& v) {
    v.field("yaw_rate_gain_s", yaw_rate_gain_s, 0.0, 50.0);
    v.field("washout_tau_s", washout_tau_s, 0.1, 60.0);
    v.field("sideslip_gain", sideslip_gain, 0.0, 50.0);
    v.field("rudder_max_deg", rudder_max_deg, 0.1, 30.0);
  }
};

// Autothrottle: airspeed -> common EPR.
struct BaselineSpeedParams {
  double kp_per_mps = 0;                   // EPR per m/s of airspeed error
  double ki_per_m = 0;
  double epr_min = 0, epr_max = 0;         // absolute EPR command limits

  template <class V> void visit(V& v) {
    v.field("kp_per_mps", kp_per_mps, 0.0, 1.0);
    v.field("ki_per_m", ki_per_m, 0.0, 1.0);
    v.field("epr_min", epr_min, 0.5, 3.0);
    v.field("epr_max", epr_max, 0.5, 3.0);
  }
};

// Band-limited derivatives that stand in for the unmeasured rates.
struct BaselineRateParams {
  double attitude_tau_s = 0;               // phi, theta, psi rate filters
  double altitude_tau_s = 0;               // vertical speed from h

  template <class V> void visit(V& v) {
    v.field("attitude_tau_s", attitude_tau_s, 0.01, 10.0);
    v.field("altitude_tau_s", altitude_tau_s, 0.01, 10.0);
  }
};

struct BaselineParams {
  BaselinePitchParams pitch;
  BaselineRollParams roll;
  BaselineYawParams yaw;
  BaselineSpeedParams speed;
  BaselineRateParams rates;

  template <class V> void visit(V& v) {
    v.field("pitch", pitch);
    v.field("roll", roll);
    v.field("yaw", yaw);
    v.field("speed", speed);
    v.field("rates", rates);
  }
  template <class C> void check(C& c) const {
    if (!(speed.epr_min < speed.epr_max)) c.fail("speed.epr_max", "must exceed speed.epr_min");
    if (!(pitch.theta_min_deg < pitch.theta_max_deg)) c.fail("pitch.theta_max_deg", "must exceed pitch.theta_min_deg");
    if (!(pitch.elevator_min_deg < pitch.elevator_max_deg))
      c.fail("pitch.elevator_max_deg", "must exceed pitch.elevator_min_deg");
    if (roll.spoiler_deadband_deg >= roll.aileron_max_deg)
      c.fail("roll.spoiler_deadband_deg", "must be below roll.aileron_max_deg");
  }
};

}  // namespace b747::control
