# Issue 15: a seeded randomised sweep of hand-overs of the 10 kg block (with handover_1kg and handover_10kg
# sweeps: 3 x 350 = 1,050 hand-overs). Lift ramps, too-little and too-far lifts, hesitations, let-gos,
# tremor, shaking, reaction delay and grip strength drawn by latin hypercube from a fixed seed.
# The property: zero premature releases (handover_premature_release), zero drops by the robot
# (handover_drop_by_robot), and every release within 1 s of sustained full support
# (handover_release_delay_s). A benchmark, not a CI test (tests/e2e runs a bounded subset):
#   clever sweep sweeps/handover_10kg.sweep.yaml --jobs 1 && clever sweep collect runs/sweeps/handover_10kg
base: ../scenarios/handover_10kg.yaml
name: handover_10kg
set: ["expect=[]", duration_s=14, handover.support_timeout_s=8, logging.state_file=false]
sampling: latin_hypercube
samples: 350
seed: 1010
parameters:
  - {key: handover.worker.grip_at_s, uniform: {low: 1.0, high: 3.0}}
  - {key: handover.worker.ramp_s, uniform: {low: 0.3, high: 4.0}}
  - {key: handover.worker.target_fraction, uniform: {low: 0.6, high: 1.3}}
  - {key: handover.worker.hesitate_at_s, uniform: {low: -1.0, high: 4.0}}
  - {key: handover.worker.hesitate_s, uniform: {low: 0.0, high: 2.0}}
  - {key: handover.worker.hesitate_fraction, uniform: {low: 0.0, high: 0.9}}
  - {key: handover.worker.let_go_at_s, uniform: {low: -1.0, high: 12.0}}
  - {key: handover.worker.reaction_delay_s, uniform: {low: 0.1, high: 0.35}}
  - {key: handover.worker.tremor.force_std_N, uniform: {low: 0.0, high: 3.0}}
  - {key: handover.worker.shake_amplitude_N, uniform: {low: 0.0, high: 10.0}}
  - {key: handover.worker.shake_frequency_hz, uniform: {low: 1.0, high: 6.0}}
  - {key: handover.worker.grip_strength_N, uniform: {low: 90, high: 250}}
metrics: [handover_result, handover_cause, handover_released, handover_release_t_s, handover_premature_release,
          handover_true_support_at_release, handover_release_above_full, handover_release_delay_s, handover_full_unreleased_max_s,
          handover_dropped, handover_drop_cause, handover_drop_by_robot, handover_drop_t_s, handover_max_support]
