# Issue 16: a person's demonstration as a regression test. The hand's wrench at the TCP was recorded
# in `clever view scenarios/guidance_arm_only.yaml --set duration_s=6 --select gripper
# --record-timeline scenarios/recorded/guidance_mouse_drag.csv` (the scripted operator off): one
# Ctrl + right-button drag of the gripper, pulled up to 60 N (the view's limit) and held 2 s, by
# xdotool under Xvfb (tests/view_e2e/drag_gripper.sh 1.0 100 2.0). This scenario is
# guidance_arm_only's set-up with that timeline as its only operator segment: its run is the live
# run, byte for byte (tests/golden/guidance_mouse_replay.csv is the live run's trajectory.csv), and
# `clever check` holds it there. The expectations say what guidance did with the push: the tool
# moved 0.158 m back and 0.122 m left in the start frame of the platform (the drag's direction on
# screen), stayed at its height, and followed its goal within 1 mm.
description: a recorded mouse drag on the gripper replayed headless (arm-only guidance)
model: ../models/scenes/factory_hall.xml
duration_s: 6
seed: 5
initial: {base_yaw_rad: 3.141592653589793}
sensors:
  ft: {bias_force_N: [3, -2, 4], bias_torque_Nm: [0.1, -0.05, 0.02], noise_force_N: 0.5, noise_torque_Nm: 0.02}
control:
  mode: guidance
  guidance: {v_max_mps: 0.15, omega_max_radps: 0.4, F_max_N: 40, M_max_Nm: 8}
  platform: {enabled: false}
operator:
  segments:
    - {start_s: 0, duration_s: 6, frame: world, shape: recorded, file: recorded/guidance_mouse_drag.csv}
expect:
  # The run is deterministic (the golden is exact); the tolerances only say "this demonstration":
  # 10 mm on a 0.1-0.16 m displacement.
  - {metric: tcp_displacement_P0_x_m, op: near, value: -0.158, tolerance: 0.01}
  - {metric: tcp_displacement_P0_y_m, op: near, value: 0.122, tolerance: 0.01}
  - {metric: tcp_displacement_P0_z_m, op: near, value: 0.0, tolerance: 0.005}
  - {metric: tcp_max_goal_error_m, op: lt, value: 0.005}
