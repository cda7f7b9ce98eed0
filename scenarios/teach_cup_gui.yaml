# Teaching the paper's way (section 5, docs/teaching.md): the crude moves by the GUI, the fine ones by
# leading. As teach_cup.yaml, the robot scans the table with its head and cuts the model of cup_2 out of
# the scan; then the worker moves the arm coarsely by the GUI (teach.gui_waypoints: the robot drives
# the arm through the 4 Hz bridge, guidance off) up and over the cup, leads the gripper down around it
# (force guidance), the gripper closes, leads it up, moves it by the GUI over the container, leads it
# down into it, the gripper opens, leads it up. Both are recorded once per control period into
# taught.yaml, the GUI's waypoints marked `source: gui` (replayed by replay_cup_gui.yaml).
description: "teach fetch-and-place of a cup: the crude moves by GUI waypoints, the fine grasp and place by leading"
model: ../models/scenes/teach_station.xml
duration_s: 52
seed: 41
initial:
  # parked to the left of the chassis, gripper pointing down at (0.12, 0.45, 0.80) m, below the head's
  # rays to the table; jaws open (100 mm between the pads)
  arm_q_rad: [1.15295, 0.355435, 0.570372, 1.46767, -0.192763, 1.37469, 0.161615]
  gripper_opening_m: 0.05
sensors:
  ft: {bias_force_N: [3, -2, 4], bias_torque_Nm: [0.1, -0.05, 0.02], noise_force_N: 0.5, noise_torque_Nm: 0.02}
control:
  mode: guidance
  guidance: {v_max_mps: 0.15, omega_max_radps: 0.4, F_max_N: 40, M_max_Nm: 8}
  platform: {enabled: false}
teach:
  enabled: true
  start_s: 0.5
  object_frame: cup
  crop_m: [0.52, 0.0, 0.755, 0.68, 0.16, 0.87]  # around cup_2, from 5 mm above the table top
  truth_body: cup_2
  scan:
    tilt_start_deg: 28
    tilt_end_deg: 45
    tilt_step_deg: 0.1
    resolution_deg: 0.25
    field_of_view_deg: 100
  object_phases: [grasp, lift]
  phases:
    - {at_s: 11, phase: approach}
    - {at_s: 21, phase: grasp}
    - {at_s: 28.5, phase: lift}
    - {at_s: 31.5, phase: transfer}
    - {at_s: 36.5, phase: place}
    - {at_s: 45, phase: retract}
  # The crude moves of the GUI: the tool's goal in W [x_m, y_m, z_m, yaw_rad] (pointing down, as it
  # is), each reached in duration_s (longer if a joint's limit, arm_bridge.qd_max_radps, needs it)
  gui_waypoints:
    - {at_s: 11, duration_s: 3, tool_W: [0.12, 0.45, 0.95, 1.5708], phase: approach, tolerance_m: 0.01}
    - {at_s: 14.5, duration_s: 5, tool_W: [0.60, 0.08, 0.95, 0.0], phase: approach, tolerance_m: 0.01}
    - {at_s: 31.5, duration_s: 4, tool_W: [0.56, -0.30, 0.95, 0.0], phase: transfer, tolerance_m: 0.01}
  end_s: 50.5
operator:
  tremor: {force_std_N: 0.5, torque_std_Nm: 0.02}
  # the fine moves, led by the worker between the crude ones (guidance of the arm, platform braked)
  segments:
    # fine: down around the cup
    - start_s: 21
      duration_s: 6
      frame: world
      shape: lead
      waypoints: [[0.60, 0.08, 0.88, 0.0], [0.60, 0.08, 0.80, 0.0]]
      stiffness_N_per_m: 1200
      damping_Ns_per_m: 200
      rot_stiffness_Nm_per_rad: 60
      rot_damping_Nms_per_rad: 6
      force_limit_N: 25
      torque_limit_Nm: 6
      reaction_delay_s: 0.15
      position_tolerance_m: 0.008
      yaw_tolerance_rad: 0.05
    # fine: the cup lifted out of its place
    - start_s: 28.5
      duration_s: 2.5
      frame: world
      shape: lead
      waypoints: [[0.60, 0.08, 0.95, 0.0]]
      stiffness_N_per_m: 1200
      damping_Ns_per_m: 200
      rot_stiffness_Nm_per_rad: 60
      rot_damping_Nms_per_rad: 6
      force_limit_N: 25
      torque_limit_Nm: 6
      reaction_delay_s: 0.15
      position_tolerance_m: 0.015
      yaw_tolerance_rad: 0.05
    # fine: down into the container
    - start_s: 36.5
      duration_s: 7.5
      frame: world
      shape: lead
      waypoints: [[0.56, -0.30, 0.815, 0.0]]
      stiffness_N_per_m: 1200
      damping_Ns_per_m: 200
      rot_stiffness_Nm_per_rad: 60
      rot_damping_Nms_per_rad: 6
      force_limit_N: 25
      torque_limit_Nm: 6
      reaction_delay_s: 0.15
      position_tolerance_m: 0.015
      yaw_tolerance_rad: 0.05
    # fine: up out of the container
    - start_s: 45.5
      duration_s: 5
      frame: world
      shape: lead
      waypoints: [[0.56, -0.30, 0.93, 0.0]]
      stiffness_N_per_m: 1200
      damping_Ns_per_m: 200
      rot_stiffness_Nm_per_rad: 60
      rot_damping_Nms_per_rad: 6
      force_limit_N: 25
      torque_limit_Nm: 6
      reaction_delay_s: 0.15
      position_tolerance_m: 0.01
      yaw_tolerance_rad: 0.05
events:
  - {at_s: 27.5, action: close_gripper}
  - {at_s: 44.5, action: open_gripper}
grasp: {object_body: cup_2}
logging: {state_rate_hz: 30}
expect:
  - {metric: teach_scanned, op: near, value: 1, tolerance: 0}
  - {metric: teach_model_points, op: gt, value: 300}       # measured 557
  - {metric: teach_waypoints, op: gt, value: 100}          # one per control period
  - {metric: teach_gui_moves_done, op: near, value: 3, tolerance: 0}
  # every GUI goal reached within its tolerance_m (1 cm) one control period after its last goal
  - {metric: teach_gui_moves_off_goal, op: near, value: 0, tolerance: 0}
  - {metric: teach_gui_max_error_m, op: lt, value: 0.00015}  # measured 0.0154 mm (10 times)
  - {metric: object_holds, op: near, value: 1, tolerance: 0}
  - {metric: object_dropped, op: near, value: 0, tolerance: 0}
  # the cup put down inside the container (its inside: x 0.415-0.705 m, y -0.415..-0.185 m, floor 0.76 m)
  - {metric: object_final_x_m, op: near, value: 0.56, tolerance: 0.145}
  - {metric: object_final_y_m, op: near, value: -0.30, tolerance: 0.115}
  - {metric: object_final_height_m, op: near, value: 0.76, tolerance: 0.003}
