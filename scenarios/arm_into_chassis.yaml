# Issue 12: the arm collides with the robot it is mounted on. Scripted joint goals (mode hold) fold
# the arm down onto the platform: shoulder forward (j2 0.45 -> 0.9), elbow folded (j4 1.65 -> 2.3), wrist
# straight (j6 -0.53 -> 0). Without the chassis the TCP would end at about (0.38, 0, 0.41) m in P, 0.11 m
# below the chassis top and inside its front face; with it the gripper lands on the chassis's front edge
# and stays there, the servos pushing at their rated torque (the clamp holds them to it).
description: the arm folded down onto the chassis stops on it
model: ../models/clever.xml
duration_s: 8
seed: 3
control: {f_c_hz: 4, mode: hold}
arm_poses:
  - {start_s: 0.5, duration_s: 3.0, offset_rad: [0, 0.45, 0, 0.65, 0, 0.5292037, 0]}
logging: {state_rate_hz: 50}
# The collision itself is what this scenario shows, so both safety functions are off: the plausibility
# monitor would stop the arm at the first blow on the chassis (the F/T reading changes by 29 N RMS per
# sample there, above its 25 N limit), and the envelope would fail the run once j6 has pressed at its rated
# torque for 0.5 s (tests/e2e/fault_injection_test.cc runs this scenario with each of them on).
safety: {monitor: {enabled: false}, envelope: {enabled: false}}
expect:
  - {metric: arm_collision_steps, op: gt, value: 3000}       # resting on the chassis from about 3 s on
  # Stopped in front of the chassis: the TCP moved back 0.32 m (measured), to x = 0.53 m in P, ahead of the
  # front face at 0.45 m; through the chassis it would move back 0.47 m, to its goal at 0.38 m.
  - {metric: tcp_displacement_P0_x_m, op: gt, value: -0.40}
