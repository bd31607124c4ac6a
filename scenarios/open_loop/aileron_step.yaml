# Open-loop aileron step from the paper's trim (Sec. V.A: 980 m, 92.6 m/s, heading 180 deg,
# flaps 20), calm air, no sensor noise: the roll mode in the roll rate's rise, the Dutch roll in
# the sideslip and yaw rate (docs/aircraft-model.md, "Open-loop responses").
# The scenario format has no command input, so the step is a runaway fault at 20 deg/s: the left
# ailerons 1 deg trailing edge down, the right ones 1 deg up (roll right), held from 5 s on.
# The outboard ailerons are active: flaps 20 unlock them. Aileron trim is 0 (symmetric aircraft).
name: aileron_step
description: open loop, aileron step 1 deg (roll right) at 5 s, paper trim, calm air
duration_s: 60
seed: 1
aircraft: ../../config/b747_100_200.yaml
initial:
  h_m: 980
  V_tas_mps: 92.6
  heading_deg: 180
  flap_deg: 20
  gear_down: false
  pitch_surface: stabilizer
  elevator_deg: 0
  lateral: zero_sideslip
controller:
  kind: open_loop
faults:
  - {t_s: 5, kind: runaway, controls: [left_outer_aileron, left_inner_aileron], target_deg: 1, rate_deg_s: 20}
  - {t_s: 5, kind: runaway, controls: [right_inner_aileron, right_outer_aileron], target_deg: -1, rate_deg_s: 20}
turbulence:
  intensity: off
wind:
  speed_mps: 0
  from_deg: 0
  profile: constant
sensors:
  noise_enabled: false
integrator:
  method: adams         # non-stiff, no Jacobian; why these tolerances: docs/closed-loop.md, "Performance"
  relative_tol: 0       # every state is held to its own absolute tolerance alone
  absolute_tol: 1.0e-8  # times the scale of each kind of state:
  absolute_tol_scale:   # 1 mm, 0.1 mm/s, 1e-8 (quaternion), 1e-6 rad/s, 1e-6 rad, EPR, gear
    position_m: 1.0e5
    velocity_mps: 1.0e4
    attitude: 1
    rate_radps: 100
    surface_rad: 100
    engine_epr: 100
    gear: 100
  max_order: 2          # the gust's slope changes every tick; higher orders fail more steps
