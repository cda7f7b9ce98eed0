# Issue 7: how robust is the shunting result to the parameters the paper set by hand (rho, epsilon, h)?
# 3 x 3 x 3 = 27 runs of zigzag_shunting.yaml (90 s simulated each). Run with
#   clever sweep sweeps/zigzag_sensitivity.sweep.yaml --jobs 2 && clever sweep collect runs/sweeps/zigzag_sensitivity
# The table in docs/zigzag_sensitivity.md was made this way.
base: ../scenarios/zigzag_shunting.yaml
name: zigzag_sensitivity
set: ["expect=[]"]
parameters:
  - {key: control.shunting.rho_per_N2m, values: [0.1, 1.0, 10.0]}
  - {key: control.shunting.epsilon_N2m, values: [-25, -50, -100]}
  - {key: control.shunting.h_m, values: [0.0125, 0.025, 0.05]}
metrics: [base_lateral_displacement_m, base_yaw_change_rad, tcp_path_length_m, lateral_per_tool_path,
          operator_done_time_s, operator_max_force_N, ik_clamped_ticks, tool_height_max_deviation_m,
          joint_limit_min_margin_rad, elbow_singularity_crossings]
