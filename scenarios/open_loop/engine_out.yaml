# Open-loop failure of the left outboard engine (#1) from the paper's trim (Sec. V.A: 980 m,
# 92.6 m/s, heading 180 deg, flaps 20), calm air, no sensor noise, controls held at trim: the
# yaw toward the dead engine excites the Dutch roll, the sideslip rolls the aircraft through the
# dihedral, the lost thrust slows it (docs/aircraft-model.md, "Open-loop responses").
name: engine_out
description: open loop, engine 1 (left outboard) fails at 5 s, paper trim, calm air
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
  - {t_s: 5, kind: engine_failure, controls: [engine_1]}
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
