# integration.study.report: a tiny study (two controllers, a disturbance cell and a two-value
# noise sweep); the test runs it with --runs 3 and recomputes the report from runs.csv.
name: tiny
seed: 11
runs_per_cell: 3
controllers: [tuned, pid]
cells:
  - {name: torque_step, group: disturbance, scenario: ../../../deploy/scenarios/disturbance.yaml}
  - {group: noise, scenario: ../../../deploy/scenarios/study/step_torque.yaml, change: noise_scale,
     values: [0, 1]}
targets:
  tracking_cell: noise_1
  disturbance_cell: torque_step
  robustness_group: noise
  adrc: tuned
  pid: pid
