# Hand-over (issue 15): the worker pushes the 5 kg block up with 130 % of its weight. That is not full
# support (the band ends at 110 %): the tone goes above the pulses' pitch, the robot never releases and times out.
description: the worker pushes up too far; the robot keeps the block
model: ../models/scenes/payload_5kg.xml
timestep_s: 0.001
duration_s: 12
seed: 44
sensors:
  ft: {noise_force_N: 0.5, noise_torque_Nm: 0.02}
control: {mode: hold}
handover:
  enabled: true
  object_body: payload_5kg
  start_s: 0.5
  retract_offset_rad: [0, -0.15, 0, -0.15, 0, 0.3, 0]
  support_timeout_s: 8
  worker:
    enabled: true
    grip_at_s: 2.0
    ramp_s: 2.0
    target_fraction: 1.3
    tremor: {force_std_N: 1.0, torque_std_Nm: 0.02, bandwidth_hz: 10}
logging: {state_rate_hz: 10}
expect:
  - {metric: handover_released, op: near, value: 0, tolerance: 0}
  - {metric: handover_result, op: near, value: 2, tolerance: 0}
  - {metric: handover_max_support, op: gt, value: 1.2}
  - {metric: handover_dropped, op: near, value: 0, tolerance: 0}
