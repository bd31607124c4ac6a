# The fault-tolerant SPC (app/include/app/spc_flight.h): outer loop (paper eqs. 1-2), the
# identification flight that initialises each SPC mode (Sec. IV), and the SPC of each mode.
# Tuning rationale: docs/closed-loop.md. Angles in rad, speeds m/s, altitudes m (SI inside).
outer:
  kp_theta: -0.002       # rad/m: 10 m error -> 0.011 rad (0.6 deg) of flight path
  ki_theta: -0.00005     # rad/(m s)
  kd_theta: -0.004       # rad/(m/s): damps the altitude response against the phugoid
  gamma_min_rad: -0.12   # -6.9 deg flight path: the descent to 100 m takes ~90 s
  gamma_max_rad: 0.09
  kp_phi: -1.0           # rad/rad: 25 deg bank for a 25 deg heading error
  ki_phi: -0.005
  kd_phi: 0.0
  phi_max_rad: 0.44      # 25 deg bank limit
  alpha_filter_s: 5.0    # low-pass on the alpha of eq. 1: unfiltered, gusts drive the pitch reference (docs/closed-loop.md)
  # eq. 1 integrates only within 25 m of the reference: integrating the last 80 m of the descent
  # made the level-off at 100 m undershoot by 11-12 m (docs/closed-loop.md)
  h_integration_band_m: 25
  # low-pass on eq. 1's altitude rate: the backward difference of the noisy altitude (0.1 m RMS
  # at 10 Hz: 1.4 m/s RMS of rate) moved the elevator at 13 deg/s RMS, 5 with it (docs/closed-loop.md)
  h_derivative_filter_s: 1.0
excitation:
  switch_probability: 0.2  # PRBS: mean hold 0.5 s
identification_s: 100      # j = 1000 samples at 10 Hz, as the paper
identification_seed: 1     # the identification flights' own seed: the same data for every run (cached)
nominal:                   # Table 1: aileron, elevator, rudder, engine
  spc:
    past_horizon: 20
    prediction_horizon: 50   # 5 s (docs/spc.md, spc-prototype-findings: 2 s loses airspeed)
    control_horizon: 5
    forgetting: 0.999
    prior_floor: 0.1
    growth_guard: true
    # a fault's first samples must not pull the model (docs/closed-loop.md); nominal flight
    # reaches 110 now and then, and a gate at 25 (30 samples) doubled the false alarms
    learning_gate_innovation: 100
    learning_gate_hold: 10
    # soft bounds by a quadratic penalty alone: the exact one (1e4 per unit of slack) turned the
    # roll-in bang-bang once the predicted alpha touched 12 deg, +-15 deg of aileron at the rate
    # limit, a false alarm on seed 11; 1e5 still does, 1e3 and 1e4 do not (docs/closed-loop.md)
    slack_linear_weight: 0
    slack_quadratic_weight: 1.0e4
    # 1 deg of theta costs as much as 1.8 m/s of V: with V at 10 the plan flew the airspeed on
    # the elevator and let theta sit 5 deg off its reference (docs/closed-loop.md)
    output_weight: [1.0e4, 3.0e4, 0, 3.0, 0, 1.0e4, 0]  # phi, theta, psi, V, alpha, beta, h (1/unit^2)
    input_weight: [1.0, 1.0, 1.0, 1.0]                   # aileron, elevator, rudder (1/rad^2), engine (1/EPR^2)
    input_rate_weight: [1.0e4, 3.0e3, 1.0e4, 1.0e3]      # per (unit/step)^2: aileron and rudder chattered at 1e3
  # engines 0.1 EPR: at 0.03 the identified thrust -> airspeed response had the wrong sign over
  # 2 s, and closed-loop data flipped it over 5 s: the SPC held idle while 20-37 m/s slow
  # (docs/closed-loop.md)
  excitation_amplitude: [0.035, 0.017, 0.035, 0.1]      # 2 deg, 1 deg, 2 deg, 0.1 EPR
  output_scale: [0.0175, 0.0175, 0.0175, 1.0, 0.0175, 0.0175, 10.0]
  # soft bounds (paper eq. 26; penalised as set above, the other modes exactly): keep the plan
  # away from stall and extreme attitudes; without them 1 of 3 seeds pitched up into stall
  # (docs/closed-loop.md)
  output_min: [-0.61, -0.26, -.inf, 75, -0.09, -0.26, -.inf]   # phi 35, theta -15, -, V, alpha -5, beta 15 deg, -
  output_max: [0.61, 0.35, .inf, 130, 0.21, 0.26, .inf]        # theta 20, alpha 12 deg
elevator_lock:             # Table 1: aileron, stabilizer, rudder, engine
  spc:
    past_horizon: 20
    prediction_horizon: 50
    control_horizon: 5
    forgetting: 0.999
    prior_floor: 0.1
    growth_guard: true
    # a fault's first samples must not pull the model (docs/closed-loop.md); nominal flight
    # reaches 110 now and then, and a gate at 25 (30 samples) doubled the false alarms
    learning_gate_innovation: 100
    learning_gate_hold: 10
    output_weight: [1.0e4, 3.0e4, 0, 3.0, 0, 1.0e4, 0]
    input_weight: [1.0, 1.0, 1.0, 1.0]                   # aileron, stabilizer, rudder (1/rad^2), engine
    input_rate_weight: [1.0e4, 3.0e3, 1.0e4, 1.0e3]
  excitation_amplitude: [0.035, 0.009, 0.035, 0.1]      # stabilizer 0.5 deg: its 0.5 deg/s rate limit
  # engines flip every 2 s on average: the 0.2 EPR swing takes 1.8 s at the 0.11 EPR/s spool-up,
  # so at 0.5 s they never reached it and the identified thrust -> airspeed response was
  # -0.03 / +0.31 m/s at 2 / 5 s; the closed loop then flipped it and held idle while 35 m/s
  # slow (seed 3 lost 351 m). The nominal and unanticipated modes keep 0.2 (docs/closed-loop.md)
  excitation_switch_probability: [0.2, 0.2, 0.2, 0.05]
  output_scale: [0.0175, 0.0175, 0.0175, 1.0, 0.0175, 0.0175, 10.0]
  output_min: [-0.61, -0.26, -.inf, 75, -0.09, -0.26, -.inf]
  output_max: [0.61, 0.35, .inf, 130, 0.21, 0.26, .inf]
unanticipated:             # Table 1: aileron, spoiler, elevator, stabilizer, rudder, left engines, right engines
  spc:
    past_horizon: 20
    # 8 s: with a dead rudder the yaw balance needs differential thrust, whose airspeed effect
    # a 5 s plan does not see; at 50 three of eight seeds ran fast and did not descend
    prediction_horizon: 80
    control_horizon: 5
    forgetting: 0.999
    prior_floor: 0.1
    growth_guard: true
    # the dead-input test (docs/closed-loop.md): a dead rudder must not be banged between its stops
    dead_input_window: 15     # 1.5 s
    # the runaway rudder gives 15000 (0.7-0.9 of J_0); healthy inputs after a false alarm gave up
    # to 3700 (0.23-0.52 of J_0) at the first setting, 100 and 0.3 (docs/closed-loop.md)
    dead_input_evidence: 3000
    dead_input_share: 0.5
    learning_delay: 15        # the test sees the first window against the model it starts from
    # beta 3e3: a dead rudder leaves a steady sideslip (paper Sec. V.C); at 1e4 the plan buys it off
    # with full differential thrust and the airspeed runs away (docs/closed-loop.md)
    output_weight: [1.0e4, 3.0e4, 0, 3.0, 0, 3.0e3, 0]
    # stabilizer 1e4: it and the elevator are one pitch control to the model; unweighted the pair
    # drifted apart (elevator at +20, stabilizer at -10) and the pitch authority was gone
    input_weight: [1.0, 1.0, 1.0, 1.0e4, 1.0, 1.0, 1.0]   # aileron, spoiler, elevator, stabilizer, rudder, engines
    input_rate_weight: [1.0e4, 1.0e4, 3.0e3, 3.0e3, 1.0e4, 1.0e3, 1.0e3]
  # engines 0.1 EPR, as the nominal mode: at 0.03 the identified thrust -> airspeed response had
  # the wrong sign, and the runaway flights that ran fast never descended; the dead-input test
  # seeks each input within its travel, so an engine pair is no longer "stuck" beyond its
  # maximum in the rudder's place (docs/closed-loop.md)
  excitation_amplitude: [0.035, 0.035, 0.017, 0.009, 0.035, 0.1, 0.1]
  output_scale: [0.0175, 0.0175, 0.0175, 1.0, 0.0175, 0.0175, 10.0]
  output_min: [-0.61, -0.26, -.inf, 75, -0.09, -0.26, -.inf]
  output_max: [0.61, 0.35, .inf, 130, 0.21, 0.26, .inf]
reconfiguration:
  elevator_lock_airspeed_increase_mps: 10   # paper Fig. 5 raises V_ref after classification; amount not stated
  airspeed_reference_rate_mps2: 0.5
