# Fault injection (issue 18): a burst of F/T noise while a worker guides the tool sideways with 30 N
# (guidance with the platform following). Extra noise of 40 N per force axis from 2.0 s for 1 s: the
# monitor sees the sample-to-sample change jump from about 1 N RMS (the sensor's 0.5 N noise and the
# arm's own dynamics; at most 13.4 N in any shipped scenario) past its 25 N limit within its 0.05 s
# window and stops the robot: the arm holds where it is, the platform brakes.
description: F/T noise burst during guidance; the monitor stops the robot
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
  - {kind: ft_noise_burst, start_s: 2.0, duration_s: 1.0, noise_force_N: 40, noise_torque_Nm: 0.5}
expect:
  - {metric: safety_stopped, op: near, value: 1, tolerance: 0}
  - {metric: safety_stop_delay_s, op: le, value: 0.25}       # within one control period of the burst
  - {metric: safety_stop_tcp_travel_m, op: lt, value: 0.01}  # and the tool stays where it was
  - {metric: safety_stop_base_travel_m, op: lt, value: 0.01}
