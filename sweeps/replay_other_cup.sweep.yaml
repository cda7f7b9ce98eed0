# Issue 14: the fetch-and-place taught on cup_2 (scenarios/taught/, from teach_cup.yaml) replayed on another cup
# of the three, cup_1 (the same make: the model of cup_2 is its model too), placed and turned anew in each
# variant in the development sweep's ranges (x 0.47-0.85 m, y -0.10-0.33 m, heading 120-240 degrees), cup_2
# and cup_3 moved aside to the far edge, the robot told roughly where the cup is (up to 3 cm and 15 degrees
# off). Its own latin hypercube (seed 4) and scanner noise seeds (201-250); nothing was set from it.
#   clever sweep sweeps/replay_other_cup.sweep.yaml --jobs 2 && clever sweep collect runs/sweeps/replay_other_cup
base: ../scenarios/replay_cup.yaml
name: replay_other_cup
set: ["expect=[]", logging.state_file=false, duration_s=90,
      "initial.objects=[{body: cup_1, x_m: 0.6, y_m: 0.08, yaw_deg: 180}, {body: cup_2, x_m: 0.95, y_m: 0.12, yaw_deg: 150}, {body: cup_3, x_m: 0.95, y_m: -0.12, yaw_deg: -150}]",
      replay.guess_body=cup_1, replay.truth_body=cup_1, replay.truth_sidecar_body=cup_2, grasp.object_body=cup_1,
      "replay.guess_offset=[0, 0, 0]"]
sampling: latin_hypercube
samples: 50
seed: 4
parameters:
  - {key: initial.objects.0.x_m, uniform: {low: 0.47, high: 0.85}}
  - {key: initial.objects.0.y_m, uniform: {low: -0.10, high: 0.33}}
  - {key: initial.objects.0.yaw_deg, uniform: {low: 120, high: 240}}
  - {key: replay.guess_offset.0, uniform: {low: -0.03, high: 0.03}}
  - {key: replay.guess_offset.1, uniform: {low: -0.03, high: 0.03}}
  - {key: replay.guess_offset.2, uniform: {low: -15, high: 15}}
  - {key: seed, values: [201, 202, 203, 204, 205, 206, 207, 208, 209, 210, 211, 212, 213, 214, 215, 216, 217, 218, 219, 220,
                         221, 222, 223, 224, 225, 226, 227, 228, 229, 230, 231, 232, 233, 234, 235, 236, 237, 238, 239, 240,
                         241, 242, 243, 244, 245, 246, 247, 248, 249, 250]}
metrics: [replay_done, replay_failure, replay_recognised, replay_icp_mse_m2, replay_icp_surface_mse_m2,
          replay_icp_inlier_fraction, localisation_position_error_m, localisation_angle_error_deg,
          object_in_container, object_upright, object_dropped, object_holds, replay_waited_s, replay_done_s, replay_drive_m,
          replay_free_space_fraction, replay_above_model_fraction, replay_grasp_turn_deg, object_tilt_deg,
          replay_turn_deg, replay_placement_mismatch_m]
