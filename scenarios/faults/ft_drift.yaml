# Fault injection (issue 18): the F/T bias drifts 4 N/s along the sensor's x from 1.0 s for 4 s (to 16 N)
# while nobody touches the tool. Guidance takes the drift for a push (a slow steady push and a drift give
# the same reading) and the tool creeps; the platform follows it. The monitor does not stop this: the
# estimated user force stays far below the 250 N no hand gives. What catches a drift is re-zeroing
# whenever nobody touches (the paper's recalibration; `recalibrate` events), not plausibility.
description: F/T bias drift with nobody touching; guidance creeps, the monitor cannot tell
model: ../../models/scenes/factory_hall.xml
duration_s: 6
seed: 5
initial: {base_yaw_rad: 3.141592653589793}
sensors:
  ft: {bias_force_N: [3, -2, 4], bias_torque_Nm: [0.1, -0.05, 0.02], noise_force_N: 0.5, noise_torque_Nm: 0.02}
control:
  mode: guidance
  guidance: {v_max_mps: 0.15, omega_max_radps: 0.4, F_max_N: 40, M_max_Nm: 8}
faults:
  - {kind: ft_drift, start_s: 1.0, duration_s: 4.0, force_N: [4, 0, 0]}
expect:
  - {metric: safety_stopped, op: near, value: 0, tolerance: 0}
  - {metric: tcp_path_length_m, op: gt, value: 0.05}   # the tool moved though nobody pushed
