# Held out (docs/teaching.md): replay_placements.sweep.yaml with another latin hypercube (seed 3) and
# other scanner noise seeds (151-200); nothing was set from it.
# Issue 14: the taught fetch-and-place (scenarios/taught/, from teach_cup.yaml) replayed with cup_2 placed
# and turned anew in each variant, the two other cups moved aside, and the robot told roughly where the cup
# is (the hint's error up to 3 cm and 15 degrees, as a world model or a worker pointing at it gives).
# Placements: x 0.47-0.85 m, y -0.10-0.33 m (the taught 0.60, 0.08 within -0.13/+0.25 and -0.18/+0.25: the
# table's near edge and the container bound the rest), heading 120-240 degrees (the taught 180 +- 60).
# Beyond the arm's reach the platform drives (replay.move_platform). docs/teaching.md has the results.
#   clever sweep sweeps/replay_placements_heldout.sweep.yaml --jobs 2 && clever sweep collect runs/sweeps/replay_placements_heldout
base: ../scenarios/replay_cup.yaml
name: replay_placements_heldout
set: ["expect=[]", logging.state_file=false, duration_s=90,
      "initial.objects=[{body: cup_2, x_m: 0.6, y_m: 0.08, yaw_deg: 180}, {body: cup_1, x_m: 0.95, y_m: 0.12, yaw_deg: 150}, {body: cup_3, x_m: 0.95, y_m: -0.12, yaw_deg: -150}]",
      replay.guess_body=cup_2, "replay.guess_offset=[0, 0, 0]"]
sampling: latin_hypercube
samples: 50
seed: 3
parameters:
  - {key: initial.objects.0.x_m, uniform: {low: 0.47, high: 0.85}}
  - {key: initial.objects.0.y_m, uniform: {low: -0.10, high: 0.33}}
  - {key: initial.objects.0.yaw_deg, uniform: {low: 120, high: 240}}
  - {key: replay.guess_offset.0, uniform: {low: -0.03, high: 0.03}}
  - {key: replay.guess_offset.1, uniform: {low: -0.03, high: 0.03}}
  - {key: replay.guess_offset.2, uniform: {low: -15, high: 15}}
  - {key: seed, values: [151, 152, 153, 154, 155, 156, 157, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167, 168,
                         169, 170, 171, 172, 173, 174, 175, 176, 177, 178, 179, 180, 181, 182, 183, 184, 185, 186,
                         187, 188, 189, 190, 191, 192, 193, 194, 195, 196, 197, 198, 199, 200]}
metrics: [replay_done, replay_failure, replay_recognised, replay_icp_mse_m2, replay_icp_surface_mse_m2,
          replay_icp_inlier_fraction, localisation_position_error_m, localisation_angle_error_deg,
          object_in_container, object_upright, object_dropped, object_holds, replay_waited_s, replay_done_s, replay_drive_m,
          replay_free_space_fraction, replay_above_model_fraction, replay_grasp_turn_deg, object_tilt_deg,
          replay_turn_deg, replay_placement_mismatch_m]
