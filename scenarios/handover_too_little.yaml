# Hand-over (issue 15): the worker lifts only 70 % of the 5 kg block's weight. The tone stays below the
# full-support pitch, the robot never opens the gripper and times out (support_timeout_s 8 s), keeping the block.
description: the worker lifts too little; the robot keeps the block
model: ../models/scenes/payload_5kg.xml
timestep_s: 0.001
duration_s: 12
seed: 43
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
    target_fraction: 0.7
    tremor: {force_std_N: 1.0, torque_std_Nm: 0.02, bandwidth_hz: 10}
logging: {state_rate_hz: 10}
expect:
  - {metric: handover_released, op: near, value: 0, tolerance: 0}
  - {metric: handover_result, op: near, value: 2, tolerance: 0}    # timed out
  - {metric: handover_cause, op: near, value: 4, tolerance: 0}     # support not full
  - {metric: handover_pulse_periods, op: near, value: 0, tolerance: 0}
  - {metric: handover_max_support, op: lt, value: 0.8}
  - {metric: handover_dropped, op: near, value: 0, tolerance: 0}
  - {metric: handover_final_mode, op: near, value: 16, tolerance: 0}
