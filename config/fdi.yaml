# Fault classifier (b747::fdi::FdiConfig): how the 747 model set is built from the plant's trim
# and linearisation (models), and how the IMM classifier decides (classifier). Design and the
# measurements behind each value: docs/fdi.md. SI units (rad for surfaces).
models:
  sample_time_s: 0.1                 # the paper's 10 Hz classifier and controller rate
  # Surfaces (0.05 s, stabilizer 0.1 s) are faster than the 0.1 s sample: taken as static. The
  # four 1 s engine lags stay states.
  static_servo_time_constant_s: 0.3
  held_controls: [outer_flaps, inner_flaps, landing_gear]  # the scenarios never move them
  # Light turbulence (scenarios' MIL-F-8785C "light" at low altitude is ~0.5-1 m/s); 2 s
  # correlation is L/V for L of ~200 m at 92.6 m/s.
  turbulence_std_mps: 0.5
  turbulence_correlation_time_s: 2.0
  sensor_noise_scale: 1.0            # the paper's Table 2 sensors
  # What the linear reduced model cannot explain, SI, phi theta psi V alpha beta h: the
  # residualised 0.05 s servo lag seen through the tiny Table 2 angle noise (2e-4 rad), and
  # 5 cm/s, 5 cm on speed and altitude.
  output_model_error_std: [2.0e-4, 2.0e-4, 2.0e-4, 5.0e-2, 2.0e-4, 2.0e-4, 5.0e-2]
  faults:
    surface_tracking_std: 0.0035     # 0.2 deg: how far a healthy surface lags its command
    lock_walk_std_per_sqrt_s: 1.7e-5 # 1e-3 deg/sqrt(s): a lock holds
    runaway_rate_std_per_s: 0.0087   # 0.5 deg/s: the stabilizer's rate limit (paper Sec. V.B)
    runaway_rate_walk_std_per_s_sqrt_s: 8.7e-4  # 0.05 deg/s/sqrt(s): a runaway is steady
classifier:
  sample_time_s: 0.1
  # Floor >> onset: the nominal estimate is mixed into each fault model with weight
  # onset/floor per step (1e-3 here), so a fault model does not track the commands and cannot
  # absorb the reduced model's mismatch with that extra freedom.
  weight_floor: 1.0e-3
  onset_probability: 1.0e-6
  recovery_probability: 1.0e-4
  weight_threshold: 0.9
  anticipated_dwell_s: 1.0
  nis_window_s: 2.0
  nis_false_alarm_probability: 1.0e-4
  unanticipated_dwell_s: 3.0         # longer than the window (docs/fdi.md, tuning rule)
  evidence_log_likelihood_ratio: 0
