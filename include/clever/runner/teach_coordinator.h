#pragma once
/// Teaching by compliant motion (skills/teaching.h, paper section 5) in a run, as one skill,
/// configured from the scenario's `teach:` section:
///   1. at the first control tick at or after teach.start_s at which no other skill has the arm,
///      it takes the arm to the scan posture (teach.scan.arm_offset_rad, out of the head's view),
///      asks for a head scan and, with the cloud, cuts the object's model out of it (teach.crop_m,
///      perception/object_model.h): the model's frame O is the object's frame of the motion;
///   2. it takes the arm back to the posture it started from and lets it go (mode 4 until then):
///      the controllers' force guidance has it, the operator leads the gripper;
///   3. from the first phase mark (teach.phases) to teach.end_s it records the tool's pose once per
///      control period (encoders and odometry through the arm's kinematic model, as the robot
///      knows it) with the jaws' command of the scenario's gripper events and the phase;
///   4. at each crude move of the GUI (teach.gui_waypoints) it takes the arm (guidance off), drives
///      it in joint space to the goal (skills/gui_move.h: one bridge goal per period, at most
///      arm_bridge.qd_max_radps per joint; a tool_W goal solved by IK at the move's start), checks
///      at the end how far the TCP is from the goal, and gives the arm back to the guidance; its
///      waypoints are recorded in the move's phase and marked as the GUI's.
/// At the end of the run WriteOutputs puts the taught motion (taught.yaml), the model (model.ply)
/// and, with teach.truth_body, the model frame's true pose in that body (model.truth.yaml, for the
/// replay's localisation error only) into the run's directory.
#include <cstdint>
#include <optional>
#include <string>

#include "clever/control/serial_chain.h"
#include "clever/perception/object_model.h"
#include "clever/runner/skill.h"
#include "clever/sim/clever_sim.h"
#include "clever/skills/gui_move.h"
#include "clever/skills/teaching.h"

namespace clever::runner {

class TeachCoordinator final : public Skill {
 public:
  static constexpr Mode kMode = static_cast<Mode>(4);

  /// Throws clever::InputError naming the `teach.*` key for bad configuration. `sim` is read at
  /// construction only (the arm's kinematic model, the jaws' stroke, the truth body's id).
  TeachCoordinator(const scenario::Scenario& s, const sim::CleverSim& sim);

  [[nodiscard]] const char* name() const override { return "teach"; }
  void OnEvent(std::int64_t tick, const scenario::Event& event) override;
  SkillStatus BeginPeriod(const ControlInput& in, SkillHost& host, PeriodClaim& claim) override;
  SkillStatus EndPeriod(const ControlInput& in, bool has_arm, SkillHost& host,
                        ControlOutput& out) override;
  void OnHeadScan(const HeadScan& scan, const Pose2& p_W) override;
  void AddMetrics(std::map<std::string, double>& metrics) override;

  /// The scan's instant: the truth body's pose then (the runner reads it from the simulation).
  [[nodiscard]] bool scanned() const { return model_.has_value(); }
  [[nodiscard]] int truth_body() const { return truth_body_; }
  void SetTruthAtScan(const Transform& X_WB) { X_WB_at_scan_ = X_WB; }

  /// Why the run taught nothing (no model scanned, no waypoint recorded), or "".
  [[nodiscard]] std::string Problem() const;
  /// taught.yaml, model.ply and (with a truth body) model.truth.yaml in `dir`, each written
  /// atomically; clever::RunError when Problem() is not empty.
  void WriteOutputs(const std::string& dir, const std::string& scenario_file) const;
  [[nodiscard]] const skills::Teaching& teaching() const { return teaching_; }

 private:
  enum class Stage { kWaiting, kToScanPose, kScanning, kBack, kLeading, kGui };
  [[nodiscard]] ArmVector StepTowards(const ArmVector& goal, const ArmVector& target) const;
  [[nodiscard]] Transform ToolPose_W(const ControlInput& in) const;
  [[nodiscard]] Transform ToolPoseAt_W(const ArmVector& q, const Pose2& p_W) const;
  /// The GUI move `gui_next_` from the bridge's goal now; "" or why it cannot be made.
  [[nodiscard]] std::string StartGuiMove(const ControlInput& in);

  scenario::TeachSettings ts_;
  double dt_s_;
  std::int64_t control_ticks_;
  std::int64_t start_at_tick_ = 0;
  double max_opening_m_;
  control::SerialChain chain_;
  skills::Teaching teaching_;
  int truth_body_ = -1;
  Stage stage_ = Stage::kWaiting;
  ArmVector q_start_ = ArmVector::Zero();
  ArmVector q_scan_ = ArmVector::Zero();
  ArmVector goal_ = ArmVector::Zero();
  double opening_cmd_m_ = 0.0;
  std::optional<perception::ObjectModel> model_;
  std::optional<Transform> X_WB_at_scan_;
  std::string failure_;
  double scan_done_s_ = -1.0;
  double pending_scan_t_s_ = 0.0;
  // The crude moves of the GUI: the next one due, the one under way, how far it has got.
  double qd_max_radps_;
  std::size_t gui_next_ = 0;
  std::optional<skills::GuiMove> gui_move_;
  Transform X_WT_gui_goal_;
  int gui_period_ = 0;
  int gui_done_ = 0;
  int gui_off_goal_ = 0;  ///< moves that ended farther from their goal than their tolerance_m
  double gui_max_error_m_ = 0.0;
  double gui_max_joint_step_rad_ = 0.0;
};

}  // namespace clever::runner
