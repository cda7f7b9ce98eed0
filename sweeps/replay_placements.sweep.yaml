# Issue 14: the taught fetch-and-place (scenarios/taught/, from teach_cup.yaml) replayed with cup_2 placed
# and turned anew in each variant, the two other cups moved aside, and the robot told roughly where the cup
# is (the hint's error up to 3 cm and 15 degrees, as a world model or a worker pointing at it gives).
# Placements: x 0.47-0.85 m, y -0.10-0.33 m (the taught 0.60, 0.08 within -0.13/+0.25 and -0.18/+0.25: the
# table's near edge and the container bound the rest), heading 120-240 degrees (the taught 180 +- 60).
# Beyond the arm's reach the platform drives (replay.move_platform). docs/teaching.md has the results.
#   clever sweep sweeps/replay_placements.sweep.yaml --jobs 2 && clever sweep collect runs/sweeps/replay_placements
base: ../scenarios/replay_cup.yaml
name: replay_placements
set: ["expect=[]", logging.state_file=false, duration_s=90,
      "initial.objects=[{body: cup_2, x_m: 0.6, y_m: 0.08, yaw_deg: 180}, {body: cup_1, x_m: 0.95, y_m: 0.12, yaw_deg: 150}, {body: cup_3, x_m: 0.95, y_m: -0.12, yaw_deg: -150}]",
      replay.guess_body=cup_2, "replay.guess_offset=[0, 0, 0]"]
sampling: latin_hypercube
samples: 50
seed: 2
parameters:
  - {key: initial.objects.0.x_m, uniform: {low: 0.47, high: 0.85}}
  - {key: initial.objects.0.y_m, uniform: {low: -0.10, high: 0.33}}
  - {key: initial.objects.0.yaw_deg, uniform: {low: 120, high: 240}}
  - {key: replay.guess_offset.0, uniform: {low: -0.03, high: 0.03}}
  - {key: replay.guess_offset.1, uniform: {low: -0.03, high: 0.03}}
  - {key: replay.guess_offset.2, uniform: {low: -15, high: 15}}
  - {key: seed, values: [101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118,
                         119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136,
                         137, 138, 139, 140, 141, 142, 143, 144, 145, 146, 147, 148, 149, 150]}
metrics: [replay_done, replay_failure, replay_recognised, replay_icp_mse_m2, replay_icp_surface_mse_m2,
          replay_icp_inlier_fraction, localisation_position_error_m, localisation_angle_error_deg,
          object_in_container, object_upright, object_dropped, object_holds, replay_waited_s, replay_done_s, replay_drive_m,
          replay_free_space_fraction, replay_above_model_fraction, replay_grasp_turn_deg, object_tilt_deg,
          replay_turn_deg, replay_placement_mismatch_m]
