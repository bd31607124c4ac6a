# The throughput campaign (docs/campaigns.md, "Throughput"): 200 runs of the 300 s paper
# flight (Sec. V.A: heading change at 100 s, descent at 200 s), two turbulence intensities,
# 100 sampled run seeds each, flown by the fault-tolerant SPC with the classifier (the
# scenario's controller); fault_sweep.yaml flies the faults.
name: paper_200
description: 2 turbulence intensities x 100 seeds of the 300 s paper flight
scenario: ../nominal.yaml
samples: 100
seed: 2008
axes:
  duration_s: [300]   # the paper's length, issue 7's measure; the scenario flies on to 360 s
  turbulence.intensity: [light, moderate]
  seed: {integer: [1, 1000000]}
