# Fault classifier (b747::fdi::FdiConfig): how the 747 model set is built from the plant's trim
# and linearisation (models), and how the IMM classifier decides (classifier). Design and the
# measurements behind each value: docs/fdi.md. SI units (rad for surfaces).
models:
  sample_time_s: 0.1                 # the paper's 10 Hz classifier and controller rate
  # Surfaces (0.05 s, stabilizer 0.1 s) are faster than the 0.1 s sample: taken as static. The
  # four 1 s engine lags stay states.
  static_servo_time_constant_s: 0.3
  held_controls: [outer_flaps, inner_flaps, landing_gear]  # the scenarios never move them
  # The fast translational gust: one sigma for the three axes, 1 m/s, with a correlation time
  # not of L/V but of 0.5 s: what matters to the filter is the sample-to-sample change, and
  # with tau = 3 s the 10 Hz innovations of V, alpha and beta in the nonlinear flight were
  # 1.4-1.9 sigma RMS; with 0.5 s they are 0.7-0.8. (This was first set against sigma_u =
  # 1.17 m/s, sigma_w = 0.77 m/s, which are not the plant's values: its
  # MIL-F-8785C light turbulence at 980 m has sigma_u = sigma_v = sigma_w = 2.215 m/s at
  # L = 533 m, aircraft/src/dryden_scales.cpp, docs/turbulence-sensors.md. The slow gust below
  # carries the u component's long part.)
  turbulence_std_mps: 1.0
  turbulence_correlation_time_s: 0.5
  # Rotary gusts: sigma_p = 1.9 sigma_w / sqrt(L_w b) = 0.006 rad/s, tau_p = 4 b / (pi V) =
  # 0.82 s; q and r (high-passed w and v over pi/(4b), pi/(3b)) are of the same size. Without
  # them every nonlinear flight in light turbulence was declared unanticipated within 5 s.
  turbulence_rate_std_radps: 0.006
  turbulence_rate_correlation_time_s: 0.8
  # A long gust: the plant's Dryden u-component itself, sigma_u = 2.215 m/s at L_u / V =
  # 533 m / 92.6 m/s = 5.76 s (MIL-F-8785C light above 2000 ft, aircraft/src/dryden_scales.cpp).
  # Without it a long gust (airspeed 4-6 m/s fast for 6 s, seed 26) was declared unanticipated
  # under both controllers; with it (1.17 m/s or 2.215 m/s alike) it is not (docs/fdi.md).
  turbulence_slow_std_mps: 2.215
  turbulence_slow_correlation_time_s: 5.76
  sensor_noise_scale: 1.0            # the paper's Table 2 sensors
  # What the linear reduced model cannot explain, SI, phi theta psi V alpha beta h: the
  # residualised 0.05 s servo lag seen through the tiny Table 2 angle noise. 5e-4 rad on the
  # attitudes: with 2e-4 the nominal model failed its NIS test during the 120 deg turn (5 of 20
  # flights declared unanticipated at 105-113 s); alpha, beta 2e-4 rad; 5 cm/s on V.
  # Heading 3e-3 rad: in the nonlinear turn the trimmed turn rate is not the flown one and the
  # heading error integrates (5e-4: 44 of 200 SPC flights declared unanticipated, heading the
  # largest innovation; 3e-3: 15 of 200). Altitude 1 m: what the linear model misses of the
  # altitude integral (5 cm: the SPC's pitch activity declared unanticipated at 15-19 s). These
  # were tuned with the kinematics linearised; they were kept with exact_kinematics below.
  output_model_error_std: [5.0e-4, 5.0e-4, 3.0e-3, 5.0e-2, 2.0e-4, 2.0e-4, 1.0]
  # The rigid-body kinematics and gravity carried exactly, the rest linearised (fdi/b747_models.h,
  # RigidKinematics): a bank built wings level then explains the 25 deg roll-in to the heading
  # change. Linearised (false): 7 of 200 SPC nominal flights raised a declaration, 5 of them in
  # the roll-in; exact: 2, both moderate, neither in the roll-in (docs/fdi.md).
  exact_kinematics: true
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
  # Against "unanticipated", the dominant fault model (weight >= 0.9 and the evidence) explains
  # the data up to twice the quantile: a linear lock model explains a real lock less well than
  # its noise says. With the exact test 2 of 12 SPC elevator-lock seeds were declared
  # unanticipated at 21.6 and 22.0 s (docs/fdi.md, Decision).
  fault_model_nis_factor: 2
scheduling:
  bank_step_rad: 0.087               # 5 deg: the turns bank 25 deg
  airspeed_step_mps: 5.0
  altitude_step_m: 200.0             # density: 2 % per 200 m
  averaging_s: 1.0
  # Where the aircraft is relative to the new trim, before the first measurement: turbulence-
  # sized velocities and rates, the attitude and altitude the averaging lags by.
  restart_velocity_std_mps: 1.0
  restart_rate_std_radps: 0.01
  restart_attitude_std_rad: 0.02
  restart_altitude_std_m: 5.0
