# Hand-over (issue 15): the worker lifts the 5 kg block's full weight (1 s ramp from t = 2 s), hears the
# pulses, then hesitates during the confirmation: the lift drops to 30 % at u = 1.45 s for 1 s and comes back.
# The robot goes back to waiting, keeps holding, and releases only after the second full support is confirmed.
description: the worker hesitates during the confirmation; released only after the re-grip
model: ../models/scenes/payload_5kg.xml
timestep_s: 0.001
duration_s: 12
seed: 45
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
    ramp_s: 1.0
    hesitate_at_s: 1.45
    hesitate_drop_s: 0.15
    hesitate_s: 1.0
    hesitate_fraction: 0.3
    tremor: {force_std_N: 1.0, torque_std_Nm: 0.02, bandwidth_hz: 10}
logging: {state_rate_hz: 10}
expect:
  - {metric: handover_released, op: near, value: 1, tolerance: 0}
  - {metric: handover_premature_release, op: near, value: 0, tolerance: 0}
  - {metric: handover_release_t_s, op: gt, value: 5.45}   # after the re-grip reached 0.95 (2 + 1.45 + 0.15 + 1 + 0.856)
  - {metric: handover_pulse_periods, op: ge, value: 2}
  - {metric: handover_release_delay_s, op: lt, value: 1.0}
  - {metric: handover_dropped, op: near, value: 0, tolerance: 0}
