# Hand-over (issue 15): the worker lifts the 5 kg block's full weight while shaking it sideways (8 N at
# 3 Hz). The period mean of the shake stays below the push threshold; released at full support, not dropped.
description: the worker shakes the block while taking it
model: ../models/scenes/payload_5kg.xml
timestep_s: 0.001
duration_s: 10
seed: 47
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
    shake_amplitude_N: 8
    shake_frequency_hz: 3
    tremor: {force_std_N: 1.0, torque_std_Nm: 0.02, bandwidth_hz: 10}
logging: {state_rate_hz: 10}
expect:
  - {metric: handover_premature_release, op: near, value: 0, tolerance: 0}
  - {metric: handover_released, op: near, value: 1, tolerance: 0}
  - {metric: handover_dropped, op: near, value: 0, tolerance: 0}
