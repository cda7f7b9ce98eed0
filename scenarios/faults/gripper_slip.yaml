# Fault injection (issue 18): the grasp gives way at 5.0 s while the arm carries the 3.2 kg workpiece
# over to the place stand (scenarios/grasp_lift_place_release.yaml): the hold is off and the jaws press
# with 5 % of their 100 N per finger, too little for the pads' friction to carry it. The workpiece slides
# out; the jaws, still commanded closed, close past where they gripped it, and the monitor stops the
# robot (it cannot see the slide itself, only the jaws closing on nothing).
description: the grasp slips while carrying the workpiece; the monitor stops the robot
model: ../../models/scenes/grasp_workpiece.xml
duration_s: 8
seed: 31
initial:
  gripper_opening_m: 0.025
control: {mode: hold}
grasp: {object_body: workpiece}
arm_poses:
  - {start_s: 1.5, duration_s: 2.5, offset_rad: [0, -0.1066, 0, -0.1059, 0, 0.2125, 0]}
  - {start_s: 4.5, duration_s: 3.0, offset_rad: [0.5, -0.1066, 0, -0.1059, 0, 0.2125, 0]}
events:
  - {at_s: 0.5, action: close_gripper}
faults:
  - {kind: gripper_slip, start_s: 5.0, duration_s: 3.0}
expect:
  - {metric: safety_stopped, op: near, value: 1, tolerance: 0}
  - {metric: safety_stop_delay_s, op: le, value: 1.0}
  - {metric: object_dropped, op: near, value: 1, tolerance: 0}
  - {metric: safety_stop_tcp_travel_m, op: lt, value: 0.01}
