# Fault injection (issue 18): every 4 Hz goal reaches the arm 0.1 s late from 1.5 s for 2 s, while a
# worker guides the tool. The arm follows the goals 0.1 s later; no goal is more than 1.4 control periods
# apart, within the monitor's 1.5, so the robot goes on.
description: late bridge goals during guidance; tolerated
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
  - {kind: bridge_late, start_s: 1.5, duration_s: 2.0, delay_s: 0.1}
expect:
  - {metric: safety_stopped, op: near, value: 0, tolerance: 0}
  - {metric: safety_bridge_gap_max_periods, op: near, value: 1.4, tolerance: 0.005}
  - {metric: tcp_displacement_P0_y_m, op: gt, value: 0.3}  # the guidance still moved the tool
