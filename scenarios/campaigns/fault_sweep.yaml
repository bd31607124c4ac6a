# A Monte-Carlo sweep over fault kinds, surfaces, onset, magnitude and turbulence of the paper
# flight: 3 fault kinds x 2 surface sets x 3 turbulence levels x 2 controllers x 10 samples
# = 360 runs, the fault-tolerant SPC against the baseline autopilot.
name: fault_sweep
description: fault kind, surfaces, onset, magnitude and turbulence of the 300 s paper flight
scenario: ../rudder_runaway.yaml
samples: 10
seed: 7
axes:
  faults[0].kind: [runaway, lock_in_place, loss_of_effectiveness]
  faults[0].controls: [[upper_rudder, lower_rudder], [upper_rudder]]
  turbulence.intensity: [off, light, moderate]
  controller.kind: [spc, baseline]
  faults[0].t_s: {uniform: [10, 60]}
  faults[0].target_deg: {uniform: [-25, 25]}     # runaway
  faults[0].position_deg: {uniform: [-10, 10]}   # lock in place
  faults[0].effectiveness: {uniform: [0, 0.5]}   # loss of effectiveness
  seed: {integer: [1, 1000000]}
