# The paper's nominal flight (Sec. V.A) flown with the paper's literal SPC settings in every
# mode: p = f = N_p = 20, N_c = 5, lambda = 0.995 (Sec. V). The project's guards stay on. How it
# flies: docs/results.md, "Beyond the paper". The fault flights: add --set faults=... (README).
name: paper_settings_nominal
description: Hallouzi & Verhaegen (2008) Sec. V.A with the paper's SPC settings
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
  kind: spc
  spc:
    file: ../../config/spc_default.yaml
    set:
      nominal.spc.prediction_horizon: 20
      nominal.spc.forgetting: 0.995
      elevator_lock.spc.prediction_horizon: 20
      elevator_lock.spc.forgetting: 0.995
      unanticipated.spc.prediction_horizon: 20
      unanticipated.spc.forgetting: 0.995
  baseline: ../../config/baseline_autopilot.yaml   # --set controller.kind=baseline flies it
classifier: ../../config/fdi.yaml   # the multiple-model classifier (docs/fdi.md); drives the SPC's reconfiguration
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
