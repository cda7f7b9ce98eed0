# Hand-over (issue 15): the worker's grip holds 48.5 N, just below the 5 kg block's 49 N. The lift reaches
# 0.99 of the weight (full support), the robot releases correctly, and the block then slips out of the worker's
# hand: a drop the worker caused (cause 2), detected with its time; not one the robot caused.
description: the worker's grip is too weak; the block slips out of the hand after the release
model: ../models/scenes/payload_5kg.xml
timestep_s: 0.001
duration_s: 8
seed: 49
sensors:
  ft: {noise_force_N: 0.5, noise_torque_Nm: 0.02}
control: {mode: hold}
handover:
  enabled: true
  object_body: payload_5kg
  start_s: 0.5
  retract_offset_rad: [0, -0.15, 0, -0.15, 0, 0.3, 0]
  worker:
    enabled: true
    grip_at_s: 2.0
    ramp_s: 2.0
    grip_strength_N: 48.5
    tremor: {force_std_N: 0.3, torque_std_Nm: 0.01, bandwidth_hz: 10}
logging: {state_rate_hz: 10}
expect:
  - {metric: handover_released, op: near, value: 1, tolerance: 0}
  - {metric: handover_premature_release, op: near, value: 0, tolerance: 0}
  - {metric: handover_dropped, op: near, value: 1, tolerance: 0}
  - {metric: handover_drop_cause, op: near, value: 2, tolerance: 0}
  - {metric: handover_drop_by_robot, op: near, value: 0, tolerance: 0}
