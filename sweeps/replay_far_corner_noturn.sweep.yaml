# sweeps/replay_far_corner.sweep.yaml with the platform's turn off (replay.max_turn_deg=0): the same placements,
# hints and noise seeds, the drive straight ahead only, as the replay was before 14b7bd4 (docs/teaching.md).
#   clever sweep sweeps/replay_far_corner_noturn.sweep.yaml --jobs 2 && clever sweep collect runs/sweeps/replay_far_corner_noturn
base: ../scenarios/replay_cup.yaml
name: replay_far_corner_noturn
set: ["expect=[]", logging.state_file=false, duration_s=90,
      "initial.objects=[{body: cup_2, x_m: 0.6, y_m: 0.08, yaw_deg: 180}, {body: cup_1, x_m: 0.95, y_m: 0.12, yaw_deg: 150}, {body: cup_3, x_m: 0.95, y_m: -0.12, yaw_deg: -150}]",
      replay.guess_body=cup_2, "replay.guess_offset=[0, 0, 0]", replay.max_turn_deg=0]
sampling: latin_hypercube
samples: 20
seed: 6
parameters:
  - {key: initial.objects.0.x_m, uniform: {low: 0.76, high: 0.85}}
  - {key: initial.objects.0.y_m, uniform: {low: 0.18, high: 0.33}}
  - {key: initial.objects.0.yaw_deg, uniform: {low: 120, high: 240}}
  - {key: replay.guess_offset.0, uniform: {low: -0.03, high: 0.03}}
  - {key: replay.guess_offset.1, uniform: {low: -0.03, high: 0.03}}
  - {key: replay.guess_offset.2, uniform: {low: -15, high: 15}}
  - {key: seed, values: [301, 302, 303, 304, 305, 306, 307, 308, 309, 310, 311, 312, 313, 314, 315, 316, 317, 318, 319, 320]}
metrics: [replay_done, replay_failure, replay_recognised, replay_icp_mse_m2, replay_icp_surface_mse_m2,
          replay_icp_inlier_fraction, localisation_position_error_m, localisation_angle_error_deg,
          object_in_container, object_upright, object_dropped, object_holds, replay_waited_s, replay_done_s, replay_drive_m,
          replay_free_space_fraction, replay_above_model_fraction, replay_grasp_turn_deg, object_tilt_deg,
          replay_turn_deg, replay_placement_mismatch_m]
