#include "clever/runner/metric_registry.h"

#include <algorithm>

#include "clever/core/error.h"
#include "clever/scenario/field_visit.h"

namespace clever::runner {

namespace {

using P = MetricPresence;

struct Entry {
  const char* name;
  const char* unit;
  const char* doc;
  P presence;
};

// The metrics of MetricsAccumulator (src/runner/metrics.cc) and of Run() (src/runner/runner.cc).
// "Truth" is the simulation's ground truth; "physics step" every MuJoCo step; "control tick" every
// 1/f_c; "control period end" the physics step that ends a control period not under the
// calibration skill (the goals are the controllers' there).
const Entry kBefore[] = {
    {"sim_time_s", "s",
     "simulated time reached (less than `duration_s` after a `stop` event or a failure)",
     P::kAlways},
    {"base_displacement_m", "m", "distance between the platform's true start and end positions",
     P::kAlways},
    {"base_forward_displacement_m", "m",
     "true displacement of the platform along its start heading", P::kAlways},
    {"base_lateral_displacement_m", "m",
     "true displacement of the platform across its start heading, left +", P::kAlways},
    {"base_yaw_change_rad", "rad", "true end heading minus start heading, wrapped to (-pi, pi]",
     P::kAlways},
    {"base_max_abs_forward_m", "m",
     "largest |true displacement along the start heading| on the way (every physics step): the "
     "room a manoeuvre needs ahead or behind",
     P::kAlways},
    {"base_max_abs_yaw_change_rad", "rad",
     "largest |true heading - start heading| on the way (every physics step)", P::kAlways},
    {"base_path_length_m", "m", "length of the platform's true path (every physics step)",
     P::kAlways},
    {"odometry_final_error_m", "m", "distance between odometry and the true position at the end",
     P::kAlways},
    {"odometry_max_error_m", "m", "largest distance between odometry and the true position",
     P::kAlways},
    {"odometry_final_yaw_error_rad", "rad", "|odometry heading - true heading| at the end",
     P::kAlways},
    {"tcp_displacement_m", "m", "distance between the TCP's start and end positions in W",
     P::kAlways},
    {"tcp_displacement_P0_x_m", "m",
     "TCP end minus start position along x of the platform's true start frame (forward)",
     P::kAlways},
    {"tcp_displacement_P0_y_m", "m", "the same along y (left)", P::kAlways},
    {"tcp_displacement_P0_z_m", "m", "the same along z (up)", P::kAlways},
    {"tcp_yaw_change_rad", "rad",
     "end minus start yaw of the TCP in W (its twist about the vertical), wrapped to (-pi, pi]",
     P::kAlways},
    {"tcp_final_speed_mps", "m/s", "TCP speed in W at the end", P::kAlways},
    {"tcp_path_length_m", "m", "length of the TCP's path in W (every physics step)", P::kAlways},
    {"tcp_guided_path_length_m", "m",
     "the same, over the control periods whose control tick was in guidance or shunting mode (not "
     "a "
     "skill's, e.g. the calibration's motion)",
     P::kAlways},
    {"tcp_max_goal_error_m", "m",
     "largest distance between the TCP and its goal at a control period end, as the controllers "
     "see it (odometry and the arm's kinematics)",
     P::kAlways},
    {"tcp_max_goal_error_true_m", "m",
     "the same with the true platform pose (adds the odometry drift)", P::kAlways},
    {"arm_min_limit_margin_rad", "rad",
     "smallest distance of an arm joint from its limit at a control period end (1e9 when no "
     "period ended)",
     P::kAlways},
    {"joint_limit_min_margin_rad", "rad",
     "smallest distance of a measured arm joint angle from the model's joint limits (`jnt_range`), "
     "over every physics step from the start (skills included); negative beyond a limit",
     P::kAlways},
    {"elbow_singularity_crossings", "count",
     "passes of the elbow (`arm_j4`) through the straight arm: physics steps, from the start, at "
     "which its angle has the sign opposite to its last non-zero value (an angle of exactly 0 "
     "keeps "
     "the sign before it)",
     P::kAlways},
    {"tool_height_max_deviation_m", "m",
     "largest |TCP height in W - its height at the first control tick in guidance or shunting "
     "mode| over the control ticks in those modes (true TCP, measured at the tick); 0 without "
     "such ticks",
     P::kAlways},
    {"arm_position_clamps", "count",
     "control ticks whose arm goal lay beyond the joint limits less `arm_bridge.limit_margin_rad`",
     P::kAlways},
    {"arm_velocity_clamps", "count",
     "control ticks whose arm goal needed more than `arm_bridge.qd_max_radps`", P::kAlways},
    {"arm_refusals", "count",
     "arm goals refused (`arm_bridge.limit_policy: refuse` and a limit violated)", P::kAlways},
    {"ik_clamped_ticks", "count",
     "control periods whose TCP goal was out of reach (IK clamped it to the reachable)",
     P::kAlways},
    {"ik_step_limited_ticks", "count",
     "control periods in which the IK's joint step bound kept it from its goal", P::kAlways},
    {"platform_singular_ticks", "count",
     "control periods in which the platform controller gave a zero command (preferred point on "
     "the wheel axis, or a non-finite input)",
     P::kAlways},
    {"law_input_rejected_periods", "count",
     "control periods in which guidance, admittance, compensation, IK or the preferred point got "
     "a non-finite input (the law held its output)",
     P::kAlways},
    {"admittance_saturated_periods", "count",
     "control periods in which the admittance law hit a velocity or step limit (law: admittance)",
     P::kAlways},
    {"odometry_jump_periods", "count",
     "control periods in which the compensation (equations 4-8) saw an implausible platform move",
     P::kAlways},
    {"pref_offset_clamped_periods", "count",
     "control periods in which the virtual preferred point's offset hit "
     "`control.shunting.offset_limit_m`",
     P::kAlways},
    {"platform_saturated_periods", "count",
     "control periods in which the platform controller scaled its command down to "
     "`control.platform` speed limits",
     P::kAlways},
    {"platform_max_abs_v_lin_mps", "m/s",
     "largest |platform speed command| after the limits, at control period ends", P::kAlways},
    {"platform_max_abs_v_rot_radps", "rad/s", "largest |platform turn rate command|, as above",
     P::kAlways},
    {"platform_limited_ticks", "count",
     "control ticks at which the `platform:` speed or acceleration limits changed the command",
     P::kAlways},
    {"pref_offset_max_abs_m", "m",
     "largest |sideways offset| of the virtual preferred point (equation 16) at a control "
     "period end",
     P::kAlways},
    {"kappa_max", "1", "largest |kappa| (equation 15) at a control tick; 0 unless shunting",
     P::kAlways},
    {"user_force_error_p95_N", "N",
     "95th percentile over the control ticks the controllers had the arm of |estimated - applied "
     "user force| (applied: the operator's, P; its mean over the period with `ft_input: "
     "period_mean`, else that of the reading's step)",
     P::kAlways},
    {"user_torque_error_p95_Nm", "N m", "the same for the moment about the TCP", P::kAlways},
    {"user_force_error_max_N", "N", "the largest of those force errors", P::kAlways},
    {"operator_max_force_N", "N",
     "largest |force| the operator applied, tremor included (every physics step)", P::kAlways},
    {"operator_max_torque_Nm", "N m", "largest |moment about the TCP| the operator applied",
     P::kAlways},
    {"operator_done_time_s", "s",
     "when every `lead` and `sideways` segment had reached its goal; -1 when not (or none)",
     P::kAlways},
    {"lead_final_position_error_m", "m",
     "at the end, distance of the TCP from the last waypoint of the last `lead` segment", P::kLead},
    {"lead_final_yaw_error_rad", "rad", "and |TCP yaw - that waypoint's yaw|, wrapped", P::kLead},
    {"lateral_per_tool_path", "m/m",
     "|base_lateral_displacement_m| / tcp_guided_path_length_m (0 when the TCP was not guided)",
     P::kAlways},
    {"sideways_goal_error_m", "m",
     "base_lateral_displacement_m minus the last `sideways` segment's `lateral_goal_m` (+: beyond "
     "a goal to the left)",
     P::kSideways},
    {"user_max_force_N", "N",
     "largest |estimated user force| (`user_f*`) at a control tick, ticks under the calibration "
     "skill included (nothing is compensated before its solve)",
     P::kAlways},
    {"user_max_torque_Nm", "N m", "largest |estimated user moment| (`user_m*`), as above",
     P::kAlways},
    {"user_max_force_no_contact_N", "N",
     "the same at control ticks of periods in which nothing touched the gripper or what it holds "
     "at any step (no operator segment active, no contact with the table or other objects), the "
     "calibration skill idle",
     P::kAlways},
    {"user_max_torque_no_contact_Nm", "N m", "the moment, as above", P::kAlways},
    {"ft_saturated_steps", "count", "physics steps with an F/T axis at its range", P::kAlways},
    {"arm_torque_max_ratio", "1",
     "largest |asked joint torque| / rated torque of any arm joint at a physics step (servo, its "
     "derivative term and feed-forward, before the clamp; above 1: the joint saturated, its "
     "applied torque `tau*` held at the rating)",
     P::kAlways},
    {"arm_torque_max_ratio_joint", "1",
     "the joint (1-7) of `arm_torque_max_ratio` (0: the arm never asked for torque)", P::kAlways},
    {"arm_torque_saturated_ticks", "count",
     "physics steps in which some arm joint asked for more than its rated torque", P::kAlways},
    {"arm_collision_steps", "count",
     "physics steps with a contact between the arm (links, gripper, fingers) and the platform, "
     "mast, head or the building (floor, walls)",
     P::kAlways},
    {"gripper_width_final_m", "m", "distance between the fingers at the end", P::kAlways},
    {"payload_model_mass_kg", "kg", "mass of the payload model the controllers use at the end",
     P::kAlways},
};

// The family of one calibration's outcome: `calibration_` + suffix for the full calibration
// (source: skill), `recalibration_` + suffix for the last mass-only recalibration.
const Entry kCalibrationFamily[] = {
    {"mass_kg", "kg", "estimated mass of everything distal of the F/T sensor", P::kAlways},
    {"mass_true_kg", "kg",
     "truth at the solve: the MJCF gripper subtree, plus `payload_body` when carried", P::kAlways},
    {"mass_error_kg", "kg", "|estimated - true mass|", P::kAlways},
    {"com_x_m", "m", "estimated centre of gravity in S, x", P::kAlways},
    {"com_y_m", "m", "the same, y", P::kAlways},
    {"com_z_m", "m", "the same, z", P::kAlways},
    {"com_true_x_m", "m", "true centre of gravity in S at the solve, x", P::kAlways},
    {"com_true_y_m", "m", "the same, y", P::kAlways},
    {"com_true_z_m", "m", "the same, z", P::kAlways},
    {"com_error_m", "m", "distance between the estimated and the true centre of gravity",
     P::kAlways},
    {"force_residual_N", "N", "RMS residual of the averaged force samples against the fit",
     P::kAlways},
    {"torque_residual_Nm", "N m", "RMS residual of the averaged torque samples against the fit",
     P::kAlways},
    {"condition_force", "1",
     "condition number of the force design matrix (payload_regressor.h scaling)", P::kAlways},
    {"condition_torque", "1", "condition number of the torque design matrix", P::kAlways},
    {"poses", "count", "poses averaged", P::kAlways},
    {"time_s", "s", "simulated time from the start to the solve", P::kAlways},
    {"total_time_s", "s", "from the start until the arm was back (-1: not back by the end)",
     P::kAlways},
    {"payload_carried", "0/1",
     "1 when `payload_body` counted as carried (it moved < 5 mm in S from start to solve)",
     P::kAlways},
};

const Entry kAfter[] = {
    {"calibration_bias_force_error_N", "N",
     "distance of the estimated force bias from the configured `sensors.ft.bias_force_N`",
     P::kCalibration},
    {"calibration_bias_torque_error_Nm", "N m",
     "distance of the estimated torque bias from `sensors.ft.bias_torque_Nm`", P::kCalibration},
    {"recalibrations", "count", "mass-only recalibrations that succeeded", P::kRecalibrate},
    {"online_payload_mass_kg", "kg", "the on-line estimator's mass estimate at the end",
     P::kOnline},
    {"online_payload_mass_set_kg", "kg",
     "the on-line estimate's mass last handed to the controllers (at the last control tick; -1: "
     "none)",
     P::kOnline},
    {"online_payload_mass_error_kg", "kg",
     "|its mass - the true mass at the end| (payload counted as by the last calibration)",
     P::kOnline},
    {"online_payload_com_error_m", "m",
     "distance of its centre of gravity from the truth at the end", P::kOnline},
    {"online_payload_updates", "count", "physics steps whose sample the estimator used",
     P::kOnline},
    {"online_payload_refused", "count",
     "samples it refused (contact possible, too fast, contact detected)", P::kOnline},
    {"online_payload_too_fast_samples", "count",
     "of those, samples refused because the sensor moved too fast for a static payload model",
     P::kOnline},
    {"online_payload_contact_samples", "count",
     "of those, samples refused because their residual showed an unscripted contact", P::kOnline},
    {"object_holds", "count",
     "times the gripper's switched hold took the object (closed jaws pressing on it)", P::kGrasp},
    {"object_held_s", "s", "simulated time the object spent in the hold", P::kGrasp},
    {"object_grip_force_N", "N",
     "mean per-finger touch sensor reading over the physics steps the object was held (0: never "
     "held)",
     P::kGrasp},
    {"object_hold_slip_m", "m",
     "largest change of the object's position in the TCP frame while held, from where each hold "
     "took it (truth)",
     P::kGrasp},
    {"object_max_lift_m", "m", "largest rise of the object above its start height (truth)",
     P::kGrasp},
    {"object_min_height_m", "m", "lowest height of the object's frame origin in W (truth)",
     P::kGrasp},
    {"object_final_x_m", "m", "x of the object's frame origin in W at the end", P::kGrasp},
    {"object_final_y_m", "m", "the same, y", P::kGrasp},
    {"object_final_height_m", "m", "height of the object's frame origin in W at the end",
     P::kGrasp},
    {"object_final_speed_mps", "m/s", "the object's speed at the end (truth)", P::kGrasp},
    {"object_release_drift_m", "m",
     "distance the object moved from where the last release left it to the end; -1: never "
     "released",
     P::kGrasp},
    {"object_fall_after_release_m", "m",
     "largest drop of the object below its height at the last release", P::kGrasp},
    {"object_dropped", "0/1",
     "1 when the object fell more than 5 cm after a release (ObjectMetrics::kDropFall_m)",
     P::kGrasp},
    {"handover_started", "0/1", "1 when the hand-over skill started", P::kHandover},
    {"handover_start_t_s", "s", "control tick at which the hand-over started (-1: never)",
     P::kHandover},
    {"handover_start_deferred_s", "s",
     "how long the start waited after handover.start_s because another skill (the payload "
     "calibration) had the arm",
     P::kHandover},
    {"handover_result", "1",
     "the state machine's outcome: 0 none (still running), 1 released, 2 timed out, 3 aborted",
     P::kHandover},
    {"handover_cause", "1",
     "why: 0 none, 1 full support confirmed, 2 hand-over pose not reached, 3 no worker, 4 support "
     "not full, 5 worker walked away, 6 horizontal push, 7 moment push, 8 invalid object model, 9 "
     "external abort, 10 support full but not settled (skills::HandoverCause)",
     P::kHandover},
    {"handover_outcome_t_s", "s", "when the outcome was decided (-1: not decided)", P::kHandover},
    {"handover_released", "0/1", "1 when the state machine commanded the gripper open",
     P::kHandover},
    {"handover_release_t_s", "s", "control tick of the release command (-1: none)", P::kHandover},
    {"handover_support_at_release", "1",
     "the skill's estimated supported fraction in the period of the release (-1: none)",
     P::kHandover},
    {"handover_max_support", "1", "largest estimated supported fraction of a control period",
     P::kHandover},
    {"handover_final_mode", "1", "the hand-over's `mode` at the end (10-17; 0 idle)", P::kHandover},
    {"handover_release_held_periods", "count",
     "control periods in which the confirmation was due but the release waited: the hand's lift "
     "still changed faster than handover.max_support_rate_N_per_s, or the support was outside "
     "the band full support begins in (0.95-1.10)",
     P::kHandover},
    {"handover_pulse_periods", "count",
     "control periods in which the two pulses of full support were played", P::kHandover},
    {"handover_object_mass_kg", "kg",
     "the object's mass as the skill took it (payload model minus the gripper alone)",
     P::kHandover},
    {"handover_tone_events_refused", "count", "tone events the audio track refused (should be 0)",
     P::kHandover},
    {"handover_true_support_at_release", "1",
     "truth: the worker's hand's vertical force over the object's weight, averaged over the "
     "control "
     "period before the release command (-1: none)",
     P::kHandover},
    {"handover_intended_support_at_release", "1",
     "truth: the lift the worker's profile meant at the release command (-1: none)", P::kHandover},
    {"handover_premature_release", "0/1",
     "1 when the release came while the true support was below 0.90 of the weight", P::kHandover},
    {"handover_release_above_full", "0/1",
     "1 when the release came while the true support was above 1.15 (pushed up)", P::kHandover},
    {"handover_release_delay_s", "s",
     "release time minus the start of the sustained full support (true support in [0.95, 1.10]) "
     "it fell in; -1: no release, or a release outside such a run",
     P::kHandover},
    {"handover_full_unreleased_max_s", "s",
     "longest run of sustained full support (true support in [0.95, 1.10]) before a release, "
     "while the skill could still release (not after a time-out or abort)",
     P::kHandover},
    {"handover_hold_slip_m", "m",
     "largest move of the object relative to the TCP while the gripper held it, from the start",
     P::kHandover},
    {"handover_fall_after_release_m", "m", "largest fall below the object's height at the release",
     P::kHandover},
    {"handover_dropped", "0/1",
     "1 when the object fell more than `handover.drop_fall_m` after the release or slipped more "
     "than `handover.slip_m` in the gripper",
     P::kHandover},
    {"handover_drop_t_s", "s", "when the drop was detected (-1: none)", P::kHandover},
    {"handover_drop_cause", "1",
     "0 none, 1 fell after the release, 2 slipped out of the worker's grip, 3 the worker let go, 4 "
     "slipped in the gripper, 5 released with no hand on it, 6 the worker lowered its lift as the "
     "gripper opened (runner::DropCause)",
     P::kHandover},
    {"handover_drop_by_robot", "0/1",
     "1 for a drop the robot caused: causes 1, 4, 5 or any drop after a premature release",
     P::kHandover},
    {"handover_worker_phase", "1",
     "the worker's hand at the end: 0 away, 1 lifting, 2 carrying, 3 let go, 4 slipped; -1 no hand",
     P::kHandover},
    {"head_scans", "count", "head scans (3D, tilt sweeps) the skills took", P::kAlways},
    {"safety_stopped", "0/1",
     "1 when the plausibility monitor stopped the robot (arm held, platform braked)", P::kAlways},
    {"safety_stop_time_s", "s", "when it did (-1: never)", P::kAlways},
    {"safety_stop_delay_s", "s",
     "from the start of the first injected fault to the safety stop (-1: no fault or no stop)",
     P::kAlways},
    {"safety_stop_tcp_travel_m", "m",
     "true path of the TCP in W after the safety stop (0: no stop)", P::kAlways},
    {"safety_stop_base_travel_m", "m", "true path of the platform after the safety stop",
     P::kAlways},
    {"safety_ft_step_rms_max_N", "N",
     "largest RMS over the monitor's window of the F/T force's sample-to-sample change (any axis)",
     P::kAlways},
    {"safety_ft_step_rms_max_Nm", "N m", "the same for the torque", P::kAlways},
    {"safety_user_force_max_N", "N",
     "largest |estimated user force| the monitor saw (control ticks)", P::kAlways},
    {"safety_tracking_error_max_rad", "rad",
     "largest |servo setpoint - joint angle| of any joint (every physics step)", P::kAlways},
    {"safety_bridge_gap_max_periods", "1",
     "longest time without a goal at the arm bridge, in control periods", P::kAlways},
    {"envelope_tcp_speed_max_mps", "m/s", "largest true TCP speed in W (every physics step)",
     P::kAlways},
    {"envelope_platform_speed_max_mps", "m/s", "largest true platform speed in W", P::kAlways},
    {"envelope_platform_rate_max_radps", "rad/s", "largest true |platform yaw rate|", P::kAlways},
    {"envelope_operator_force_max_N", "N", "largest |force of the operator's hand on the gripper|",
     P::kAlways},
    {"envelope_joint_torque_ratio_max", "1",
     "largest |joint torque demand| / rated torque of any joint (every physics step)", P::kAlways},
    {"envelope_torque_saturation_max_s", "s",
     "longest time a joint's torque demand stayed above its rated torque", P::kAlways},
    {"teach_scanned", "0/1", "1 when the teaching run's scan gave the object's model", P::kTeach},
    {"teach_model_points", "count", "points of the object's model cut out of the scan", P::kTeach},
    {"teach_waypoints", "count", "waypoints recorded (one per control period of the recording)",
     P::kTeach},
    {"teach_duration_s", "s", "span of the recorded motion", P::kTeach},
    {"teach_gui_moves_done", "count", "crude moves of the GUI (teach.gui_waypoints) completed",
     P::kTeachGui},
    {"teach_gui_moves_missing", "count",
     "crude moves of the GUI not completed by the end of the run", P::kTeachGui},
    {"teach_gui_max_error_m", "m",
     "largest distance of the TCP (encoders, odometry) from a GUI move's goal one control period "
     "after its last goal",
     P::kTeachGui},
    {"teach_gui_moves_off_goal", "count",
     "GUI moves that ended farther from their goal than their `tolerance_m`", P::kTeachGui},
    {"teach_gui_max_joint_speed_radps", "rad/s",
     "largest joint speed the GUI moves commanded (goal change per control period)", P::kTeachGui},
    {"teach_gui_waypoints", "count", "recorded waypoints marked `source: gui` in taught.yaml",
     P::kTeachGui},
    {"replay_phase", "1",
     "the replay at the end: 0 idle, 1 to scan pose, 2 scanning, 3 to start, 4 following, 5 done, "
     "6 failed, 7 driving (skills::ReplayPhase)",
     P::kReplay},
    {"replay_failure", "1", "0 none, 1 not recognised, 2 unreachable, 3 no scan", P::kReplay},
    {"replay_done", "0/1", "1 when the whole taught motion was performed", P::kReplay},
    {"replay_done_s", "s", "when the replay finished (done or failed; -1: not)", P::kReplay},
    {"replay_waited_s", "s",
     "time the motion's clock waited for the arm to catch up (jumps between the object's frame "
     "and W)",
     P::kReplay},
    {"replay_drive_m", "m",
     "the platform's drive along its heading for the object's part of the motion (0: none)",
     P::kReplay},
    {"replay_turn_deg", "deg",
     "the platform's turn in place before that drive (0: none; positive to the left)", P::kReplay},
    {"replay_placement_mismatch_m", "m",
     "how far the object's part of the motion, as placed, is from the taught path relative to "
     "the arm's first joint (turned about its axis; -1: not computed)",
     P::kReplay},
    {"replay_max_tracking_error_m", "m",
     "largest IK residual of a period the motion's clock waited in", P::kReplay},
    {"replay_recognised", "0/1", "1 when ICP recognised the model in the scan", P::kReplay},
    {"replay_icp_mse_m2", "m^2", "point-to-point MSE of the kept matches (-1: no scan)",
     P::kReplay},
    {"replay_icp_surface_mse_m2", "m^2", "point-to-plane MSE of the kept matches (-1: none)",
     P::kReplay},
    {"replay_icp_inlier_fraction", "1", "model points with a kept match", P::kReplay},
    {"replay_icp_hypotheses", "count", "ICP alignments tried (positions x headings)", P::kReplay},
    {"replay_free_space_fraction", "1",
     "of the chosen hypothesis's model points, the fraction in the scan's free space (-1: not "
     "computed, replay.free_space off)",
     P::kReplay},
    {"replay_above_model_fraction", "1",
     "of the scan's points over the chosen hypothesis's model, the fraction above its top (-1: "
     "not computed, replay.above_model off)",
     P::kReplay},
    {"replay_grasp_turn_deg", "deg",
     "the turn of the object's part of the motion about the object's axis "
     "(replay.grasp_about_axis; "
     "0: none)",
     P::kReplay},
    {"replay_grasp_obstacle_points", "count",
     "scan points within replay.finger_clearance_m of the open fingers at the grasp heading "
     "nearest "
     "the arm's (0: clear, or unchecked)",
     P::kReplay},
    {"localisation_position_error_m", "m",
     "distance of the localised model frame from its true pose at the scan (-1: none)",
     P::kReplayTruth},
    {"localisation_angle_error_deg", "deg",
     "rotation angle between the localised and the true model frame (-1: none)", P::kReplayTruth},
    {"object_in_container", "0/1",
     "1 when the truth body ends inside `replay.container_inside_m` of the container",
     P::kReplayContainer},
    {"object_tilt_deg", "deg", "the truth body's z axis from W's at the end", P::kReplayContainer},
    {"object_upright", "0/1", "1 when object_tilt_deg is at most 10", P::kReplayContainer},
};

constexpr const char* kFamilyPrefixes[] = {"calibration_", "recalibration_"};
constexpr P kFamilyPresence[] = {P::kCalibration, P::kRecalibration};

std::vector<MetricInfo> Build() {
  std::vector<MetricInfo> out;
  for (const Entry& e : kBefore) out.push_back({e.name, e.unit, e.doc, e.presence});
  for (int f = 0; f < 2; ++f) {
    for (const Entry& e : kCalibrationFamily) {
      out.push_back({std::string(kFamilyPrefixes[f]) + e.name, e.unit, e.doc, kFamilyPresence[f]});
    }
  }
  for (const Entry& e : kAfter) out.push_back({e.name, e.unit, e.doc, e.presence});
  return out;
}

// A Markdown table row; a `|` in a cell is escaped.
std::string Row(const std::string& names, const std::string& unit, const std::string& present,
                const std::string& doc) {
  std::string row = "|";
  for (const std::string* cell : {&names, &unit, &present, &doc}) {
    row += " ";
    for (const char c : *cell) row += c == '|' ? std::string("\\|") : std::string(1, c);
    row += " |";
  }
  return row + "\n";
}

}  // namespace

const std::vector<MetricInfo>& Metrics() {
  static const std::vector<MetricInfo> metrics = Build();
  return metrics;
}

const MetricInfo* FindMetric(const std::string& name) {
  const auto& all = Metrics();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const MetricInfo& m) { return m.name == name; });
  return it == all.end() ? nullptr : &*it;
}

bool CanBePresent(MetricPresence p, const scenario::Scenario& s) {
  const bool recalibrate = std::any_of(s.events.begin(), s.events.end(), [](const auto& e) {
    return e.action == scenario::EventAction::kRecalibrate;
  });
  switch (p) {
    case P::kAlways:
      return true;
    case P::kLead:
      return std::any_of(s.operator_.segments.begin(), s.operator_.segments.end(),
                         [](const auto& g) { return g.shape == scenario::OperatorShape::kLead; });
    case P::kCalibration:
      return s.calibration.source == scenario::CalibrationSource::kSkill;
    case P::kRecalibration:
    case P::kRecalibrate:
      return recalibrate;
    case P::kOnline:
      return s.calibration.online;
    case P::kSideways:
      return std::any_of(
          s.operator_.segments.begin(), s.operator_.segments.end(),
          [](const auto& g) { return g.shape == scenario::OperatorShape::kSideways; });
    case P::kGrasp:
      return !s.grasp.object_body.empty();
    case P::kHandover:
      return s.handover.enabled;
    case P::kTeach:
      return s.teach.enabled;
    case P::kTeachGui:
      return s.teach.enabled && !s.teach.gui_waypoints.empty();
    case P::kReplay:
      return s.replay.enabled;
    case P::kReplayTruth:
      return s.replay.enabled && !s.replay.truth_body.empty();
    case P::kReplayContainer:
      return s.replay.enabled && !s.replay.container_body.empty() && !s.replay.truth_body.empty();
  }
  return true;
}

std::string PresenceRequirement(MetricPresence p) {
  switch (p) {
    case P::kAlways:
      return "";
    case P::kLead:
      return "a `lead` operator segment";
    case P::kCalibration:
      return "`calibration.source: skill`";
    case P::kRecalibration:
    case P::kRecalibrate:
      return "a `recalibrate` event";
    case P::kOnline:
      return "`calibration.online: true`";
    case P::kSideways:
      return "a `sideways` operator segment";
    case P::kGrasp:
      return "`grasp.object_body`";
    case P::kHandover:
      return "`handover.enabled: true`";
    case P::kTeach:
      return "`teach.enabled: true`";
    case P::kTeachGui:
      return "`teach.gui_waypoints`";
    case P::kReplay:
      return "`replay.enabled: true`";
    case P::kReplayTruth:
      return "`replay.truth_body`";
    case P::kReplayContainer:
      return "`replay.truth_body` and `replay.container_body`";
  }
  return "";
}

std::string MetricsMarkdown() {
  std::string md = "| metric | unit | present with | meaning |\n|---|---|---|---|\n";
  const auto code = [](const std::string& name) { return "`" + name + "`"; };
  for (const Entry& e : kBefore)
    md += Row(code(e.name), e.unit, PresenceRequirement(e.presence), e.doc);
  for (const Entry& e : kCalibrationFamily) {
    md += Row(
        code(std::string(kFamilyPrefixes[0]) + e.name) + ", " +
            code(std::string(kFamilyPrefixes[1]) + e.name),
        e.unit,
        PresenceRequirement(kFamilyPresence[0]) + " / " + PresenceRequirement(kFamilyPresence[1]),
        e.doc);
  }
  for (const Entry& e : kAfter)
    md += Row(code(e.name), e.unit, PresenceRequirement(e.presence), e.doc);
  return md;
}

void CheckExpectationMetrics(const scenario::Scenario& s) {
  for (std::size_t i = 0; i < s.expect.size(); ++i) {
    const scenario::Expectation& e = s.expect[i];
    const std::string key = "expect." + std::to_string(i) + ".metric";
    const std::string file =
        e.source_override.empty() ? s.source_file : "--set " + e.source_override;
    const MetricInfo* m = FindMetric(e.metric);
    if (m == nullptr) {
      std::vector<std::string> names;
      for (const MetricInfo& info : Metrics()) names.push_back(info.name);
      const std::string hint = scenario::ClosestMatch(e.metric, names);
      throw InputError(file, e.source_line, key,
                       "'" + e.metric + "' is not a metric" +
                           (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                           "; the metrics are listed by `clever metrics` and in "
                           "scenarios/README.md");
    }
    if (!CanBePresent(m->presence, s)) {
      throw InputError(file, e.source_line, key,
                       "'" + e.metric + "' is only measured with " +
                           PresenceRequirement(m->presence) +
                           ", which this scenario does not have");
    }
  }
}

}  // namespace clever::runner
