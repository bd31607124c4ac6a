# NASA CR-2144 (Heffley & Jewell 1972) Table IX-3, flight condition 1: sea level,
# V_T 221 ft/s, landing (flaps 30, gear down); published alpha0 8.50 deg, trim stabiliser not published;
# W 564,032 lb (the mass in config/b747_100_200.yaml). Open loop, calm air, no sensor noise: the
# bare airframe whose modes CR-2144 Tables IX-5 and IX-9 print (docs/trim-linearize.md).
name: cr2144_fc1
description: CR-2144 FC1, landing (flaps 30, gear down), sea level, V_T 221 ft/s
duration_s: 60
seed: 1
aircraft: ../../config/b747_100_200.yaml
initial:
  h_m: 0
  V_tas_mps: 67.3608      # 221 ft/s
  heading_deg: 0
  flap_deg: 30
  gear_down: true
  pitch_surface: stabilizer
  elevator_deg: 0
  lateral: zero_sideslip
controller:
  kind: open_loop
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
