# Hand-over (issue 15): a 1 kg block, the worker lifts it fast (0.4 s ramp) at t = 2 s. Released only
# after the 0.5 s confirmation of full support, within 1 s of it; never dropped.
description: hand-over of a 1 kg block to a worker lifting fast
model: ../models/scenes/payload_1kg.xml
timestep_s: 0.001
duration_s: 8
seed: 42
sensors:
  ft: {noise_force_N: 0.5, noise_torque_Nm: 0.02}
control: {mode: hold}
handover:
  enabled: true
  object_body: payload_1kg
  start_s: 0.5
  retract_offset_rad: [0, -0.15, 0, -0.15, 0, 0.3, 0]
  worker:
    enabled: true
    grip_at_s: 2.0
    ramp_s: 0.4
    tremor: {force_std_N: 0.5, torque_std_Nm: 0.01, bandwidth_hz: 10}
logging: {state_rate_hz: 10}
expect:
  - {metric: handover_released, op: near, value: 1, tolerance: 0}
  - {metric: handover_premature_release, op: near, value: 0, tolerance: 0}
  - {metric: handover_release_delay_s, op: lt, value: 1.0}
  - {metric: handover_dropped, op: near, value: 0, tolerance: 0}
  - {metric: handover_final_mode, op: near, value: 15, tolerance: 0}
