# Fault injection (issue 18): every kind of fault in one guided run, one after the other, each with its
# own window (the soak sweep, sweeps/soak_faults.sweep.yaml, draws their times and sizes). As shipped the
# first, a noise burst at 1.5 s, stops the robot; with the monitor off (--set safety.monitor.enabled=false)
# the controllers meet all nine and the run must still end without a crash or a NaN.
description: all nine faults in one guided run (the soak's base)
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
    - {start_s: 1, duration_s: 4, frame: platform, shape: constant, force_N: [0, 30, 0], torque_Nm: [0, 0, 0]}
faults:
  - {kind: ft_noise_burst, start_s: 1.5, duration_s: 0.3, noise_force_N: 40, noise_torque_Nm: 0.5}
  - {kind: ft_drift, start_s: 2.0, duration_s: 2.0, force_N: [4, 0, 0], torque_Nm: [0, 0, 0]}
  - {kind: ft_overload, start_s: 2.5, duration_s: 0.1, force_N: [900, 0, 0], torque_Nm: [0, 0, 0]}
  - {kind: ft_stale, start_s: 3.0, duration_s: 0.2}
  - {kind: odometry_slip, start_s: 3.2, duration_s: 1.0, slip_fraction: 0.3, wheel: 0}
  - {kind: bridge_late, start_s: 3.5, duration_s: 0.5, delay_s: 0.1}
  - {kind: bridge_missed, start_s: 4.0, duration_s: 0.5}
  - {kind: joint_stuck, start_s: 4.5, duration_s: 1.0, joint: 1}
  - {kind: gripper_slip, start_s: 5.0, duration_s: 0.5}
expect:
  - {metric: safety_stopped, op: near, value: 1, tolerance: 0}
  - {metric: safety_stop_time_s, op: le, value: 1.55}
