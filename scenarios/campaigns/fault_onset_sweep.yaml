# The paper's two faults at other onsets, angles and targets (issue 6's generalisation, issue 5's
# latency table; docs/fdi.md, docs/results.md): the elevator lock at a sampled angle and onset,
# the rudder runaway to a sampled side and onset, light turbulence, 40 draws each, flown by the
# fault-tolerant SPC. summary.csv has the classifier's final mode and latency per run.
name: fault_onset_sweep
description: elevator lock and rudder runaway, onset 20-80 s, lock angle -4..+2 deg, runaway to -25 or +25 deg
scenario: ../elevator_lock.yaml
samples: 40
seed: 23
axes:
  faults[0]:
    - {t_s: 18, kind: lock_in_place, controls: [right_inner_elevator, left_inner_elevator, right_outer_elevator, left_outer_elevator], position_deg: -2.33}
    - {t_s: 18, kind: runaway, controls: [upper_rudder, lower_rudder], target_deg: -25, rate_deg_s: 50}
  faults[0].t_s: {uniform: [20, 80]}
  faults[0].position_deg: {uniform: [-4, 2]}   # the lock; ignored by the runaway
  faults[0].target_deg: {choice: [-25, 25]}    # the runaway; ignored by the lock
  seed: {integer: [1, 1000000]}
