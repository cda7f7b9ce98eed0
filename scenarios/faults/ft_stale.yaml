# Fault injection (issue 18): the F/T interface stops updating at 2.0 s (a dropout: the last sample is
# given again and again). A sensor with noise never gives the same six numbers twice, so five identical
# samples in a row (5 ms) stop the robot.
description: stale F/T readings during guidance; the monitor stops the robot
model: ../../models/scenes/factory_hall.xml
duration_s: 6
seed: 5
initial: {base_yaw_rad: 3.141592653589793}
sensors:
  ft: {bias_force_N: [3, -2, 4], bias_torque_Nm: [0.1, -0.05, 0.02], noise_force_N: 0.5, noise_torque_Nm: 0.02}
control:
  mode: guidance
  guidance: {v_max_mps: 0.15, omega_max_radps: 0.4, F_max_N: 40, M_max_Nm: 8}
operator:
  segments:
    - {start_s: 1, duration_s: 4, frame: platform, shape: constant, force_N: [0, 30, 0]}
faults:
  - {kind: ft_stale, start_s: 2.0, duration_s: 1.0}
expect:
  - {metric: safety_stopped, op: near, value: 1, tolerance: 0}
  - {metric: safety_stop_delay_s, op: le, value: 0.006}
  - {metric: safety_stop_tcp_travel_m, op: lt, value: 0.01}
  - {metric: safety_stop_base_travel_m, op: lt, value: 0.01}
