# Safe hand-over (issue 15, paper section 6): the robot presents a 5 kg block (payload_5kg.xml: held by
# the gripper's switched hold) and a worker's hand grips it at t = 2 s and lifts it with a slow ramp (3 s
# up to its whole weight), with tremor. The skill estimates the supported fraction from the F/T reading
# and the ideal payload model, plays the rising tone, the two pulses at full support, confirms for 0.5 s
# and only then opens the gripper; the worker carries the block on, 0.3 m away. The skill retracts.
description: hand-over of a 5 kg block to a worker lifting slowly
model: ../models/scenes/payload_5kg.xml
timestep_s: 0.001
duration_s: 10
seed: 41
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
    ramp_s: 3.0
    target_fraction: 1.0
    tremor: {force_std_N: 1.0, torque_std_Nm: 0.02, bandwidth_hz: 10}
logging: {state_rate_hz: 10}
expect:
  - {metric: handover_released, op: near, value: 1, tolerance: 0}
  - {metric: handover_premature_release, op: near, value: 0, tolerance: 0}
  - {metric: handover_dropped, op: near, value: 0, tolerance: 0}
  - {metric: handover_release_delay_s, op: lt, value: 1.0}
  - {metric: handover_final_mode, op: near, value: 15, tolerance: 0}
