# Replay of the taught fetch-and-place (paper section 5, docs/teaching.md) with the cup moved and turned:
# cup_2 stands 4 cm further and 5 cm to the left of where it was taught, turned 30 degrees. The robot scans
# the table, finds the cup by ICP of the taught model (scenarios/taught/cup.ply, cut out of the teaching
# run's scan) from where it was taught, places the taught motion's grasp and lift where the cup is now and
# its transfer and placement where the container stands (W), and performs it through the 4 Hz arm bridge.
# The taught files come from `clever run scenarios/teach_cup.yaml` (taught.yaml, model.ply,
# model.truth.yaml copied to scenarios/taught/).
description: replay the taught fetch-and-place with the cup moved 6.4 cm and turned 30 degrees
model: ../models/scenes/teach_station.xml
duration_s: 90
seed: 43
initial:
  arm_q_rad: [1.15295, 0.355435, 0.570372, 1.46767, -0.192763, 1.37469, 0.161615]
  gripper_opening_m: 0.05
  objects:
    - {body: cup_2, x_m: 0.64, y_m: 0.13, yaw_deg: 210}
sensors:
  ft: {bias_force_N: [3, -2, 4], bias_torque_Nm: [0.1, -0.05, 0.02], noise_force_N: 0.5, noise_torque_Nm: 0.02}
control:
  mode: hold
  platform: {enabled: false}
replay:
  enabled: true
  start_s: 0.5
  taught_file: taught/cup.taught.yaml
  model_file: taught/cup.ply
  guess: [0.60, 0.08, 0.755, 0]  # where the cup was taught
  scan: {tilt_start_deg: 28, tilt_end_deg: 45, tilt_step_deg: 0.1, resolution_deg: 0.25, field_of_view_deg: 100}
  joint_speed_radps: 0.4
  # The drive toward the cup at most 0.18 m: further in, the arm's shoulder (the j2 module, 0.078 m
  # from the first joint's axis at the table top's height, the first joint 0.12 m ahead of P) meets
  # the table's near edge (x 0.40 m) with 2 cm to spare at 0.182 m (docs/teaching.md).
  max_drive_m: 0.18
  # When that bound keeps the cup farther than taught, the platform first turns in place toward where the
  # motion fits the arm best, at most 15 degrees either way: turned 15 degrees and driven in to the bound,
  # the chassis' front corner passes the table's near leg (x 0.40-0.45 m, |y| 0.45-0.50 m) 5.8 cm clear
  # (20 degrees: 0.9 cm); the turn itself, where the platform stood, 8 cm (docs/teaching.md).
  max_turn_deg: 15
  # Recognition thresholds of this station (docs/teaching.md), kept from the half-shell model: above the
  # same cup's largest errors over the 50 development scans with the model that has the cup's top
  # (point-to-point 3.4e-5, surface 6.1e-6 m^2), far below the workpiece's smallest (8.1e-4, 7.2e-4).
  max_mse_m2: 6.0e-5
  max_surface_mse_m2: 1.5e-5
  # The 1.5 times larger cup fits the model as well as the cup (its errors overlap): it is told by the
  # scan rising above the model's top (the same cup: 0 in all 600 fits of the development scans; the
  # larger cup at least 0.040).
  above_model: true
  max_above_model_fraction: 0.02
  # The heading from the scan's free space: of the fits at the cup, those that put the fewest model
  # points where the laser saw through (the model fits the wall and top at many headings, the handle
  # decides), the lowest surface MSE among those with the fewest; docs/teaching.md has the measurements.
  free_space: true
  free_space_tolerance: 0
  # The cup is grasped from the side that meets the arm as taught, its handle kept within 30
  # degrees of its taught side of the jaws or of the opposite one (docs/teaching.md).
  grasp_about_axis: true
  max_feature_turn_deg: 30
  truth_body: cup_2
  container_body: container
  container_inside_m: [0.145, 0.115, 0.12]
grasp: {object_body: cup_2}
logging: {state_rate_hz: 30}
expect:
  - {metric: replay_recognised, op: near, value: 1, tolerance: 0}
  - {metric: replay_done, op: near, value: 1, tolerance: 0}
  - {metric: localisation_position_error_m, op: lt, value: 0.005}
  # The heading of a one-view model is good to a few degrees at this station, not to the ICP benchmark's
  # 2 (synthetic, from 15 degrees off): over the 50 development placements the right cups' headings were
  # 1.9 degrees off at the median and 9.9 at most (docs/teaching.md); this placement's fits from 30 and 60
  # degrees end 4 degrees apart with the same errors (6.6 degrees off). 10: within what the station shows.
  - {metric: localisation_angle_error_deg, op: lt, value: 10}
  - {metric: object_in_container, op: near, value: 1, tolerance: 0}
  - {metric: object_upright, op: near, value: 1, tolerance: 0}
  - {metric: object_dropped, op: near, value: 0, tolerance: 0}
