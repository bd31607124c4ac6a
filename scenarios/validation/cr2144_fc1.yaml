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
  method: adams
  relative_tol: 1.0e-6
  absolute_tol: 1.0e-8
