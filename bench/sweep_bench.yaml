# 40 short variants of the demonstration (4 s simulated each) for bench/sweep_bench.sh.
base: ../scenarios/demo_push.yaml
set: [duration_s=4, "expect=[]"]
metrics: [operator_max_force_N, user_max_force_N, base_forward_displacement_m, tcp_displacement_m]
parameters:
  - {key: operator.segments.0.to_force_N.1, values: [10, 20, 30, 40]}
  - {key: sensors.ft.noise_force_N, grid: {from: 0, to: 1.8, count: 10}}
