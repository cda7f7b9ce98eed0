# Section 4.7, Figure 9: the same sideways displacement with classic force guidance (fixed preferred point).
# Only the tool can be moved, so the worker leads it on a zigzag: forward and to the left, then back and to
# the left, repeated until the platform stands 0.8 m to the left of where it started. Compare with
# zigzag_shunting.yaml.
description: zigzag sideways displacement with classic force guidance (paper Figure 9)
model: ../models/scenes/factory_hall.xml
duration_s: 90
seed: 21
initial: {base_yaw_rad: 3.141592653589793}  # facing the open hall, tool ahead of the platform (Figure 3)
sensors:
  ft: {bias_force_N: [3, -2, 4], bias_torque_Nm: [0.1, -0.05, 0.02], noise_force_N: 0.5, noise_torque_Nm: 0.02}
control:
  f_c_hz: 4                       # the paper's control rate
  mode: guidance
  guidance: {planar: true, v_max_mps: 0.15, omega_max_radps: 0.4, F_max_N: 40, M_max_Nm: 8}
  platform: {g_P_per_s: 1.0, r_pref_P_m: [0.85, 0.0], v_lin_max_mps: 0.3, v_rot_max_radps: 0.6}
operator:
  tremor: {force_std_N: 1.0, torque_std_Nm: 0.05}
  segments:
    - start_s: 1
      duration_s: 88
      shape: sideways
      strategy: classic
      lateral_goal_m: 0.8
      tolerance_m: 0.05
      heading_tolerance_rad: 0.1
      stroke_m: 0.6
      turn_rad: 0.5
      symbol_force_N: 30
      symbol_torque_Nm: 4
      stiffness_N_per_m: 300
      damping_Ns_per_m: 40
      rot_stiffness_Nm_per_rad: 12
      rot_damping_Nms_per_rad: 2
      force_limit_N: 55
      torque_limit_Nm: 6
      reaction_delay_s: 0.2
      position_tolerance_m: 0.06
logging: {rate_hz: 4}
expect:
  - {metric: base_lateral_displacement_m, op: near, value: 0.8, tolerance: 0.1}
  - {metric: operator_done_time_s, op: gt, value: 0}
  - {metric: operator_max_force_N, op: lt, value: 60}
  # The arm stays in the plane and in a good posture (issue 13's bounds): the tool within 2 cm of its height
  # at the start of guidance (measured 0.26 mm, the servos' tracking: the IK keeps height and tilt before the
  # planar axes), every joint more than 0.05 rad from its limit (0.14 rad, j6 at -1.86), and the elbow never through the
  # straight arm (the IK keeps it bent on its side).
  - {metric: tool_height_max_deviation_m, op: lt, value: 0.02}
  - {metric: joint_limit_min_margin_rad, op: gt, value: 0.05}
  - {metric: elbow_singularity_crossings, op: le, value: 0}
  # No phantom push (issue 20): with nobody touching, the user wrench is the F/T noise alone. Unfiltered
  # noise of 0.5 N and 0.02 N m per axis, read once per control tick, puts 1 N at only 2 sigma of the
  # force's norm (chi, 3 dof; 26 % of ticks exceed it): 5 sigma, 2.5 N, is the noise bound (1.5e-5 a
  # tick). The torque about the TCP (0.155 m from S) has sigma sqrt(0.02^2 + (0.155 * 0.5)^2) = 0.080
  # N m across the tool: 5 sigma, 0.4 N m. The phantom was 10-11 N (109 N with 10 kg).
  - {metric: user_max_force_no_contact_N, op: lt, value: 2.5}
  - {metric: user_max_torque_no_contact_Nm, op: lt, value: 0.4}
