# The default control study (docs/control-study.md is its report). Seven controllers on the
# same X-Cell 60 class model, sensors, actuator limits and 1 kHz rate:
#   tuned  the shipped ADRC (TD + linear ESO + linear NLSEF + eq 24 decoupling, with rotor
#          rate compensation and input-lag model: docs/tuning.md)
#   ladrc  Gao's linear ADRC, bandwidth form, same decoupling, none of the additions
#   pid    cascaded PID of the PX4 / ArduPilot kind, tuned to the ADRC's rise time
#   paper  the paper's section 4.1 preset as written (NLSEF sign corrected): only where it is
#          informative, since it never settles
#   paper_literal  the same with eq (23)'s sign as printed (defect 1): the paper test only
#   angle_eso  the best ADRC found with the ESO on the attitude alone (ablation): the paper,
#          coupled and torque cells, to show what the gyro in the observer brings
#   delay_tolerant  the slower preset tuned.yaml was before (ablation): torque, noise and
#          delay cells, to show what the faster observer costs in delay margin
# Run: build/bin/heli-study --study deploy/study/default.yaml --out build/control-study \
#        --publish docs/control-study.md
name: default
description: >-
  ADRC against a cascaded PID and a linear ADRC on the X-Cell 60 class helicopter model:
  tracking, body-torque and wind disturbances, sensor noise and delay, true inertia and mass
  away from the design model, reduced actuator travel, and random parameter draws.
seed: 1
runs_per_cell: 50
controllers: [tuned, ladrc, pid, paper, ../config/controller/ablation/paper_literal.yaml,
              ../config/controller/ablation/angle_eso.yaml,
              ../config/controller/ablation/delay_tolerant.yaml]
cells:
  # Tracking and disturbance scenarios as shipped.
  - {name: paper_test, group: tracking, scenario: ../scenarios/paper.yaml}
  - {name: coupled, group: tracking, scenario: ../scenarios/coupled.yaml,
     controllers: [tuned, ladrc, pid, angle_eso]}
  - {name: sweep, group: tracking, scenario: ../scenarios/sweep.yaml,
     controllers: [tuned, ladrc, pid]}
  - {name: doublets_sines, group: tracking, scenario: ../scenarios/doublets.yaml,
     controllers: [tuned, ladrc, pid]}
  - {name: torque_step, group: disturbance, scenario: ../scenarios/disturbance.yaml,
     controllers: [tuned, ladrc, pid, paper, angle_eso, delay_tolerant]}
  # The torque steps again with an oracle that cancels the torque from its onset through the
  # actuators (the anchor in the report's torque table).
  - {name: torque_oracle, group: disturbance, scenario: ../scenarios/disturbance.yaml,
     change: oracle_feedforward, value: 1, controllers: [tuned, pid]}
  - {name: gust_dryden, group: disturbance, scenario: ../scenarios/gust.yaml,
     controllers: [tuned, ladrc, pid]}
  # Sweeps on the step + torque scenario.
  - {group: noise, scenario: ../scenarios/study/step_torque.yaml, change: noise_scale,
     values: [0, 1, 3], controllers: [tuned, ladrc, pid, delay_tolerant]}
  - {group: delay, scenario: ../scenarios/study/step_torque.yaml, change: sensor_delay_ms,
     values: [0, 5, 10, 20], controllers: [tuned, ladrc, pid, delay_tolerant]}
  - {group: inertia, scenario: ../scenarios/study/step_torque.yaml, change: inertia_scale,
     values: [0.7, 0.85, 1.0, 1.15, 1.3], controllers: [tuned, ladrc, pid]}
  - {group: mass, scenario: ../scenarios/study/step_torque.yaml, change: mass_scale,
     values: [0.8, 1.0, 1.2], controllers: [tuned, ladrc, pid]}
  - {group: travel, scenario: ../scenarios/study/step_torque.yaml, change: cyclic_travel_scale,
     values: [0.5, 0.25], controllers: [tuned, ladrc, pid]}
  - {name: random_mismatch, group: monte_carlo, scenario: ../scenarios/study/step_torque.yaml,
     change: random_mismatch, value: 0.3, controllers: [tuned, ladrc, pid]}
targets:
  tracking_cell: paper_test
  disturbance_cell: torque_step
  robustness_group: inertia
  adrc: tuned
  pid: pid
  min_iae_ratio: 2
  oracle_cell: torque_oracle
discussion: control-study-discussion.md
