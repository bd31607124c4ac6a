# paper_200.yaml's 200 flights (the same sampled seeds) flown by the baseline autopilot, with
# the classifier in the loop but nothing reconfigured: its false alarms without the SPC's
# manoeuvres (docs/fdi.md, Phase 3).
name: paper_200_baseline
description: 2 turbulence intensities x 100 seeds of the 300 s paper flight, flown by the baseline autopilot
scenario: ../baseline/nominal.yaml
samples: 100
seed: 2008
axes:
  duration_s: [300]   # the paper's length, issue 7's measure; the scenario flies on to 360 s
  turbulence.intensity: [light, moderate]
  seed: {integer: [1, 1000000]}
