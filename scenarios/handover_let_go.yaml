# Hand-over (issue 15): the worker lifts the 5 kg block's full weight, then lets go during the
# confirmation and walks away. The robot never opens the gripper: back to waiting, then aborted (walked away).
description: the worker lets go during the confirmation and walks away; the robot keeps the block
model: ../models/scenes/payload_5kg.xml
timestep_s: 0.001
duration_s: 10
seed: 46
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
    let_go_at_s: 1.45
    tremor: {force_std_N: 1.0, torque_std_Nm: 0.02, bandwidth_hz: 10}
logging: {state_rate_hz: 10}
expect:
  - {metric: handover_released, op: near, value: 0, tolerance: 0}
  - {metric: handover_result, op: near, value: 3, tolerance: 0}   # aborted
  - {metric: handover_cause, op: near, value: 5, tolerance: 0}    # worker walked away
  - {metric: handover_dropped, op: near, value: 0, tolerance: 0}
  - {metric: handover_final_mode, op: near, value: 17, tolerance: 0}
