# The conventional (baseline) autopilot: docs/baseline-autopilot.md. Read into
# b747::control::BaselineParams. Gains designed on the 747 linearised at the paper's condition
# (980 m, 92.6 m/s, flaps 20, CR-2144 FC2 mass); margins and responses are asserted by
# tests/app/baseline_linear_test.cpp and tests/app/baseline_flight_test.cpp.
pitch:
  altitude_gain_per_s: 0.1
  climb_rate_max_mps: 8
  descent_rate_max_mps: 9
  vertical_accel_max_mps2: 0.6
  vertical_speed_kp_rad_per_mps: 0.02
  vertical_speed_ki_rad_per_m: 0.0012
  flight_path_feedforward: 1.0
  turn_pitch_gain: 0.3
  theta_min_deg: -10
  theta_max_deg: 15
  theta_kp: 2.0
  theta_ki_per_s: 0.3
  pitch_rate_gain_s: 2.5
  thrust_pitch_compensation_rad: 0.16
  elevator_min_deg: -20
  elevator_max_deg: 20
roll:
  heading_kp: 1.0
  bank_max_deg: 25
  bank_rate_max_deg_s: 3
  phi_kp: 2.0
  phi_ki_per_s: 0.1
  roll_rate_gain_s: 0.8
  aileron_max_deg: 20
  spoiler_deadband_deg: 5
  spoiler_gearing: 3
  spoiler_max_deg: 45
yaw:
  yaw_rate_gain_s: 1.5
  washout_tau_s: 3
  sideslip_gain: 1.0
  rudder_max_deg: 25
speed:
  kp_per_mps: 0.05
  ki_per_m: 0.0007
  epr_min: 1.0
  epr_max: 1.5
rates:
  attitude_tau_s: 0.2
  altitude_tau_s: 0.5
