# Open-loop elevator doublet from the paper's trim (Sec. V.A: 980 m, 92.6 m/s, heading 180 deg,
# flaps 20), calm air, no sensor noise: the bare airframe's short period in the first seconds,
# then the phugoid (docs/aircraft-model.md, "Open-loop responses").
# The scenario format has no command input, so the doublet is three runaway faults in sequence
# on all four elevators (a later fault on a control replaces the earlier one): 3 deg trailing
# edge up (nose up) at 5 s, 3 deg down at 7 s, back to the trim position 0 deg at 9 s, each at
# 30 deg/s. The stabiliser trims, so the elevators' trim position is 0 deg.
name: elevator_doublet
description: open loop, elevator doublet -3/+3 deg (2 s each) at 5 s, paper trim, calm air
duration_s: 120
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
  - {t_s: 5, kind: runaway, controls: [left_outer_elevator, left_inner_elevator, right_inner_elevator, right_outer_elevator], target_deg: -3, rate_deg_s: 30}
  - {t_s: 7, kind: runaway, controls: [left_outer_elevator, left_inner_elevator, right_inner_elevator, right_outer_elevator], target_deg: 3, rate_deg_s: 30}
  - {t_s: 9, kind: runaway, controls: [left_outer_elevator, left_inner_elevator, right_inner_elevator, right_outer_elevator], target_deg: 0, rate_deg_s: 30}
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
