# The paper's nominal flight (Sec. V.A): straight and level at 980 m, 92.6 m/s, heading 180 deg;
# heading change to 300 deg at T = 100 s; descent to 100 m at T = 200 s.
name: nominal
description: Hallouzi & Verhaegen (2008) Sec. V.A, no fault
duration_s: 360   # the paper flies 300 s; the descent to 100 m (from T = 200 s) needs ~110 s at idle, so the level-off is flown too
seed: 1
aircraft: ../config/b747_100_200.yaml
initial:
  h_m: 980
  V_tas_mps: 92.6
  heading_deg: 180
  flap_deg: 20          # CR-2144 FC2 configuration; docs/aircraft-model.md says why
  gear_down: false
  pitch_surface: stabilizer
  lateral: zero_sideslip
controller:
  kind: spc
  spc: ../config/spc_default.yaml
  baseline: ../config/baseline_autopilot.yaml   # --set controller.kind=baseline flies it
classifier: ../config/fdi.yaml   # the multiple-model classifier (docs/fdi.md); drives the SPC's reconfiguration
references:
  - {t_s: 100, psi_deg: 300}
  - {t_s: 200, h_m: 100}
turbulence:
  intensity: light      # MIL-F-8785C 1e-2 exceedance; the paper does not state its intensity
wind:
  speed_mps: 0
  from_deg: 0
  profile: constant
sensors:
  noise_enabled: true   # Table 2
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
