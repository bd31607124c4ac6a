# paper_200.yaml with the plant integrated by the one-step Dormand-Prince pair instead of CVODE
# Adams (docs/closed-loop.md, Performance): the throughput measurement of docs/campaigns.md.
name: paper_200_dopri5
description: 2 turbulence intensities x 100 seeds of the 300 s paper flight, Dormand-Prince
scenario: ../nominal.yaml
samples: 100
seed: 2008
axes:
  duration_s: [300]   # the paper's length, issue 7's measure; the scenario flies on to 360 s
  turbulence.intensity: [light, moderate]
  integrator.method: [dopri5]
  seed: {integer: [1, 1000000]}
