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
  # residualised 0.05 s servo lag seen through the tiny Table 2 angle noise. 5e-4 rad on the
  # attitudes: with 2e-4 the nominal model failed its NIS test during the 120 deg turn (5 of 20
  # flights declared unanticipated at 105-113 s); alpha, beta 2e-4 rad; 5 cm/s and 5 cm on V, h.
  output_model_error_std: [5.0e-4, 5.0e-4, 5.0e-4, 5.0e-2, 2.0e-4, 2.0e-4, 5.0e-2]
  faults:
    # 1 deg: the spread of a lock angle about the command when the IMM hands a lock model the
    # nominal estimate. With 0.2 deg the lock model took > 3 s to reach a 2.33 deg lock and
    # every model failed its NIS test first (unanticipated, 1 of 3 seeds). It does not act on
    # the nominal model's likelihood (the nominal's copy of the command is not observed).
    surface_tracking_std: 0.0175
    lock_walk_std_per_sqrt_s: 1.7e-5 # 1e-3 deg/sqrt(s): a lock holds
    runaway_rate_std_per_s: 0.0087   # 0.5 deg/s: the stabilizer's rate limit (paper Sec. V.B)
    runaway_rate_walk_std_per_s_sqrt_s: 8.7e-4  # 0.05 deg/s/sqrt(s): a runaway is steady
classifier:
  sample_time_s: 0.1                 # equal to models.sample_time_s (checked)
  # Floor >> onset: the nominal estimate is mixed into each fault model with weight
  # onset/floor per step (1e-3 here), so a fault model does not track the commands and cannot
  # absorb the reduced model's mismatch with that extra freedom.
  weight_floor: 1.0e-3
  onset_probability: 1.0e-6
  recovery_probability: 1.0e-4       # a declared fault is latched anyway; keeps Pi stochastic
  weight_threshold: 0.9              # a fault model dominates at 90 % of the probability
  # 2.5 s: for the first ~2 s after an elevator lock the stabilizer-runaway model can fit the
  # pitch transient as well (with 1 s, 1 of 3 seeds was declared stabilizer_runaway at 19.6 s).
  anticipated_dwell_s: 2.5
  nis_window_s: 2.0                  # 20 samples: chi-square(140) tests, and the evidence window
  nis_false_alarm_probability: 1.0e-4  # size of each window test (chi-square quantile)
  unanticipated_dwell_s: 3.0         # longer than the window (docs/fdi.md, tuning rule)
  # A fault model must beat the nominal by e^20 over the 2 s window: without it, the
  # stabilizer-runaway model (the stabilizer never moves, so it is nominal plus a free pitch
  # moment) was declared: 14 of 20 nominal flights declared an anticipated fault (13
  # stabilizer_runaway, 1 aileron_lock) with the other values as here but tracking 0.2 deg,
  # attitude model error 2e-4 rad, dwell 1 s.
  evidence_log_likelihood_ratio: 20
