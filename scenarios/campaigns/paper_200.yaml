# The throughput campaign (docs/campaigns.md, "Throughput"): 200 runs of the 300 s paper
# flight (Sec. V.A: heading change at 100 s, descent at 200 s), two turbulence intensities,
# 100 sampled run seeds each. Open loop for now, so fault runs would leave the envelope long
# before 300 s; fault_sweep.yaml flies the faults.
name: paper_200
description: 2 turbulence intensities x 100 seeds of the 300 s paper flight
scenario: ../nominal.yaml
samples: 100
seed: 2008
axes:
  turbulence.intensity: [light, moderate]
  seed: {integer: [1, 1000000]}
