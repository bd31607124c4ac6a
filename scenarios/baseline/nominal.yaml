# The paper's nominal flight (Sec. V.A): straight and level at 980 m, 92.6 m/s, heading 180 deg;
# heading change to 300 deg at T = 100 s; descent to 100 m at T = 200 s.
# Flown by the baseline autopilot (the paper's grey lines); ../nominal.yaml flies the SPC.
name: baseline_nominal
description: Hallouzi & Verhaegen (2008) Sec. V.A, no fault
duration_s: 360   # the paper flies 300 s; the descent to 100 m (from T = 200 s) needs ~110 s at idle, so the level-off is flown too
seed: 1
aircraft: ../../config/b747_100_200.yaml
initial:
  h_m: 980
  V_tas_mps: 92.6
  heading_deg: 180
  flap_deg: 20          # CR-2144 FC2 configuration; docs/aircraft-model.md says why
  gear_down: false
  pitch_surface: stabilizer
  lateral: zero_sideslip
controller:
  kind: baseline       # the conventional autopilot the paper flies in grey (docs/baseline-autopilot.md)
  baseline: ../../config/baseline_autopilot.yaml
classifier: ../../config/fdi.yaml   # classifies, but the baseline does not reconfigure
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
  method: adams         # non-stiff: no Jacobian; 7x faster than BDF here (docs/performance.md)
  relative_tol: 1.0e-6
  absolute_tol: 1.0e-8
