# NASA CR-2144 (Heffley & Jewell 1972) Table IX-3, flight condition 2: sea level,
# V_T 278 ft/s, power approach (flaps 20, gear up, 1.4 V_s); published alpha0 5.70 deg, stabiliser -2.1 deg;
# W 564,032 lb (the mass in config/b747_100_200.yaml). Open loop, calm air, no sensor noise: the
# bare airframe whose modes CR-2144 Tables IX-5 and IX-9 print (docs/trim-linearize.md).
name: cr2144_fc2
description: CR-2144 FC2, power approach (flaps 20, gear up, 1.4 V_s), sea level, V_T 278 ft/s
duration_s: 60
seed: 1
aircraft: ../../config/b747_100_200.yaml
initial:
  h_m: 0
  V_tas_mps: 84.7344      # 278 ft/s
  heading_deg: 0
  flap_deg: 20
  gear_down: false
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
