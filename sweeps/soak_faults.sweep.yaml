# Issue 18: the soak. 1,000 seeded random variants of scenarios/faults/all_faults.yaml: every fault's
# start (up to twice the run, so some never act), length and size, the worker's push, the control mode,
# the platform and the monitor on or off, the scenario seed. The property: no crash (every variant ends
# with a summary), no NaN, and every run that fails says why (docs/robustness.md, "Soak"). A benchmark, not
# a CI test:
#   clever sweep sweeps/soak_faults.sweep.yaml --jobs 2 && clever sweep collect runs/sweeps/soak_faults
base: ../scenarios/faults/all_faults.yaml
name: soak_faults
set: ["expect=[]", logging.state_file=false]
sampling: random
samples: 1000
seed: 18
parameters:
  - {key: seed, values: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]}
  - {key: control.mode, values: [hold, guidance, shunting]}
  - {key: control.platform.enabled, values: [true, false]}
  - {key: safety.monitor.enabled, values: [true, false]}
  - {key: operator.segments.0.force_N.0, uniform: {low: -60, high: 60}}
  - {key: operator.segments.0.force_N.1, uniform: {low: -60, high: 60}}
  - {key: operator.segments.0.force_N.2, uniform: {low: -60, high: 60}}
  - {key: operator.segments.0.torque_Nm.2, uniform: {low: -8, high: 8}}
  - {key: faults.0.start_s, uniform: {low: 0, high: 12}}
  - {key: faults.0.duration_s, uniform: {low: 0.001, high: 3}}
  - {key: faults.0.noise_force_N, uniform: {low: 0, high: 200}}
  - {key: faults.0.noise_torque_Nm, uniform: {low: 0, high: 20}}
  - {key: faults.1.start_s, uniform: {low: 0, high: 12}}
  - {key: faults.1.duration_s, uniform: {low: 0.001, high: 6}}
  - {key: faults.1.force_N.0, uniform: {low: -100, high: 100}}
  - {key: faults.1.force_N.2, uniform: {low: -100, high: 100}}
  - {key: faults.1.torque_Nm.1, uniform: {low: -10, high: 10}}
  - {key: faults.2.start_s, uniform: {low: 0, high: 12}}
  - {key: faults.2.duration_s, uniform: {low: 0.001, high: 1}}
  - {key: faults.2.force_N.1, uniform: {low: -5000, high: 5000}}
  - {key: faults.2.torque_Nm.0, uniform: {low: -500, high: 500}}
  - {key: faults.3.start_s, uniform: {low: 0, high: 12}}
  - {key: faults.3.duration_s, uniform: {low: 0.001, high: 3}}
  - {key: faults.4.start_s, uniform: {low: 0, high: 12}}
  - {key: faults.4.duration_s, uniform: {low: 0.001, high: 6}}
  - {key: faults.4.slip_fraction, uniform: {low: -0.9, high: 5}}
  - {key: faults.4.wheel, values: [0, 1]}
  - {key: faults.5.start_s, uniform: {low: 0, high: 12}}
  - {key: faults.5.duration_s, uniform: {low: 0.001, high: 6}}
  - {key: faults.5.delay_s, uniform: {low: 0, high: 2}}
  - {key: faults.6.start_s, uniform: {low: 0, high: 12}}
  - {key: faults.6.duration_s, uniform: {low: 0.001, high: 6}}
  - {key: faults.7.start_s, uniform: {low: 0, high: 12}}
  - {key: faults.7.duration_s, uniform: {low: 0.001, high: 6}}
  - {key: faults.7.joint, values: [1, 2, 3, 4, 5, 6, 7]}
  - {key: faults.8.start_s, uniform: {low: 0, high: 12}}
  - {key: faults.8.duration_s, uniform: {low: 0.001, high: 6}}
metrics: [safety_stopped, safety_stop_time_s, safety_stop_delay_s, safety_stop_tcp_travel_m, safety_stop_base_travel_m,
          envelope_tcp_speed_max_mps, envelope_platform_speed_max_mps, envelope_operator_force_max_N,
          envelope_torque_saturation_max_s, odometry_max_error_m, sim_time_s]
