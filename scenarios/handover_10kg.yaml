# Hand-over (issue 15): the 10 kg block, carried gripper down (payload_10kg.xml: pointing down the
# block's moment about j6 is within the module's rating), lifted with a 3 s ramp. Released at full support.
description: hand-over of a 10 kg block, gripper down
model: ../models/scenes/payload_10kg.xml
timestep_s: 0.001
duration_s: 10
seed: 48
sensors:
  ft: {noise_force_N: 0.5, noise_torque_Nm: 0.02}
control: {mode: hold}
handover:
  enabled: true
  object_body: payload_10kg
  start_s: 0.5
  retract_offset_rad: [0, -0.15, 0, -0.15, 0, 0.3, 0]
  worker:
    enabled: true
    grip_at_s: 2.0
    ramp_s: 3.0
    carry_W_m: [0.3, 0, 0]
    tremor: {force_std_N: 2.0, torque_std_Nm: 0.05, bandwidth_hz: 10}
logging: {state_rate_hz: 10}
expect:
  - {metric: handover_released, op: near, value: 1, tolerance: 0}
  - {metric: handover_premature_release, op: near, value: 0, tolerance: 0}
  - {metric: handover_release_delay_s, op: lt, value: 1.0}
  - {metric: handover_dropped, op: near, value: 0, tolerance: 0}
