# Fault injection (issue 18): the 4 Hz goals from 2.0 s for 1 s never reach the arm (the link is down)
# while a worker guides the tool. The arm reaches the last goal it had and holds; 1.5 control periods
# after that goal the monitor stops the robot (the platform, whose commands do arrive, brakes too).
description: missed bridge goals during guidance; the watchdog stops the robot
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
  - {kind: bridge_missed, start_s: 2.0, duration_s: 1.0}
expect:
  - {metric: safety_stopped, op: near, value: 1, tolerance: 0}
  - {metric: safety_stop_delay_s, op: le, value: 0.25}
  - {metric: safety_stop_tcp_travel_m, op: lt, value: 0.01}
  - {metric: safety_stop_base_travel_m, op: lt, value: 0.01}
