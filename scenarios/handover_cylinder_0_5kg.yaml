# Hand-over (issue 15): the lightest object, a 0.5 kg cylinder (handover_cylinder_0_5kg.xml), lifted with a 1 s
# ramp and 0.5 N of tremor (10 % of its weight). Released at full support within 1 s; never dropped.
description: hand-over of a 0.5 kg cylinder
model: ../models/scenes/handover_cylinder_0_5kg.xml
timestep_s: 0.001
duration_s: 8
seed: 50
sensors:
  ft: {noise_force_N: 0.5, noise_torque_Nm: 0.02}
control: {mode: hold}
handover:
  enabled: true
  object_body: handover_cylinder
  start_s: 0.5
  retract_offset_rad: [0, -0.15, 0, -0.15, 0, 0.3, 0]
  worker:
    enabled: true
    grip_at_s: 2.0
    ramp_s: 1.0
    tremor: {force_std_N: 0.5, torque_std_Nm: 0.01, bandwidth_hz: 10}
logging: {state_rate_hz: 10}
expect:
  - {metric: handover_released, op: near, value: 1, tolerance: 0}
  - {metric: handover_premature_release, op: near, value: 0, tolerance: 0}
  - {metric: handover_release_delay_s, op: lt, value: 1.0}
  - {metric: handover_dropped, op: near, value: 0, tolerance: 0}
  - {metric: handover_final_mode, op: near, value: 15, tolerance: 0}
