# The rudder runaway beyond the paper's seed (issue 6's generalisation, docs/results.md): both
# rudders run away at T = 18 s to -25 deg (the paper) or +25 deg, in light and in moderate
# turbulence, on seeds 1-24 each: 96 flights of 360 s, flown by the fault-tolerant SPC. A flight
# counts as flown when it completes, ends the heading change within 5 deg (|psi_deg_end_err_p2|
# <= 5, at 199.9 s) and descends to 80-110 m (80 < h_m_min_p3 <= 110); the count per cell is in
# docs/results.md, with the command that reads it from summary.csv.
name: rudder_runaway_robustness
description: rudder runaway to -25 or +25 deg, light and moderate turbulence, seeds 1-24
scenario: ../rudder_runaway.yaml
axes:
  faults[0].target_deg: [-25, 25]
  turbulence.intensity: [light, moderate]
  seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24]
