# The throughput campaign: 200 runs of the 300 s paper flight (Sec. V), rudder runaway and
# elevator lock-in-place with sampled onset, magnitude and run seed (docs/campaigns.md).
name: paper_200
description: 2 fault kinds x 100 samples of the 300 s paper flight
scenario: ../rudder_runaway.yaml
set:
  log.deflate_level: 0        # a campaign writes 200 logs: trade disk for CPU (docs/log-format.md)
samples: 100
seed: 2008
axes:
  faults[0]:
    - {t_s: 18, kind: runaway, controls: [upper_rudder, lower_rudder], target_deg: -25, rate_deg_s: 50}
    - {t_s: 18, kind: lock_in_place, controls: [right_inner_elevator, left_inner_elevator, right_outer_elevator, left_outer_elevator], position_deg: 2.33}
  faults[0].t_s: {uniform: [10, 60]}
  seed: {integer: [1, 1000000]}
