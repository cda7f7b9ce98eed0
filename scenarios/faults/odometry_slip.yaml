# Fault injection (issue 18): the left wheel slips while the platform drives a scripted course (mode
# hold): its encoder counts 30 % more than its ground travel from 2 s for 3 s. Odometry turns and drifts
# away from the truth, and the encoders alone cannot show it (a slipping wheel turns as commanded): the
# monitor does not stop the robot. Detecting slip needs a second source of motion (a gyro, scan
# matching), which this model of Clever does not have.
description: wheel slip while driving; odometry drifts, the monitor cannot tell
model: ../../models/scenes/factory_hall.xml
duration_s: 8
seed: 7
initial: {base_yaw_rad: 3.14159}
sensors:
  ft: {noise_force_N: 0.5, noise_torque_Nm: 0.02}
control: {mode: hold}
platform_script:
  - {start_s: 1.0, duration_s: 5.0, v_lin_mps: 0.3, v_rot_radps: 0.0}
faults:
  - {kind: odometry_slip, start_s: 2.0, duration_s: 3.0, slip_fraction: 0.3, wheel: 0}
expect:
  - {metric: safety_stopped, op: near, value: 0, tolerance: 0}
  - {metric: odometry_final_error_m, op: gt, value: 0.05}
