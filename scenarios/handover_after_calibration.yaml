# Hand-over after the payload calibration (issue 15): the calibration skill (calibration.source: skill)
# has the arm from t = 0, moving the gripper with the 5 kg block through its poses, when the hand-over is
# due (start_s: 0.5). The hand-over waits until the calibration has finished and starts with the payload
# model it leaves: the object's mass is the calibrated gripper + block minus the gripper alone. The worker
# grips at 20 s and lifts slowly; released at full support as in handover_slow_ramp.
description: hand-over of a 5 kg block that waits for the payload calibration
model: ../models/scenes/payload_5kg.xml
timestep_s: 0.001
duration_s: 28
seed: 43
sensors:
  ft: {noise_force_N: 0.5, noise_torque_Nm: 0.02}
control: {mode: hold}
calibration: {source: skill, payload_body: payload_5kg}
handover:
  enabled: true
  object_body: payload_5kg
  start_s: 0.5
  retract_offset_rad: [0, -0.15, 0, -0.15, 0, 0.3, 0]
  worker:
    enabled: true
    grip_at_s: 20.0
    ramp_s: 3.0
    target_fraction: 1.0
    tremor: {force_std_N: 1.0, torque_std_Nm: 0.02, bandwidth_hz: 10}
logging: {state_rate_hz: 10}
expect:
  - {metric: handover_start_deferred_s, op: gt, value: 0}
  - {metric: calibration_payload_carried, op: near, value: 1, tolerance: 0}
  - {metric: handover_object_mass_kg, op: near, value: 5.0, tolerance: 0.15}
  - {metric: handover_released, op: near, value: 1, tolerance: 0}
  - {metric: handover_premature_release, op: near, value: 0, tolerance: 0}
  - {metric: handover_dropped, op: near, value: 0, tolerance: 0}
  - {metric: handover_release_delay_s, op: lt, value: 1.0}
  - {metric: handover_final_mode, op: near, value: 15, tolerance: 0}
