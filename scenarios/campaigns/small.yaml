# Smoke test: 8 short runs (20 s each) of the rudder runaway flight, fault kind and
# turbulence on a grid, onset time and run seed sampled. tools/campaign small.yaml -o out/small
name: small
description: two fault kinds x two turbulence levels x two sampled onsets, 20 s each
scenario: ../rudder_runaway.yaml
set:
  duration_s: 20
  references: []            # the paper's reference events come after 20 s
  controller.kind: open_loop  # a smoke test of the machinery: SPC is not yet robust (docs/closed-loop.md)
samples: 2
seed: 1
axes:
  faults[0].kind: [runaway, lock_in_place]
  turbulence.intensity: [off, light]
  faults[0].t_s: {uniform: [2, 8]}
  seed: {integer: [1, 1000000]}
