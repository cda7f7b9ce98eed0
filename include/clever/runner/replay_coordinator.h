#pragma once
/// Replay of a taught motion (skills/replay.h, paper section 5) in a run, as one skill,
/// configured from the scenario's `replay:` section: the taught-motion file and the object's
/// model are read at construction; from the first control tick at or after replay.start_s at
/// which no other skill has the arm it has the arm to the end of the run (mode 5): scan posture,
/// head scan, recognition and localisation by ICP from replay.guess, the motion placed where the
/// object is, followed through the IK and the 4 Hz bridge, the jaws commanded as taught.
///
/// Truth (metrics only, never given to the skill): with replay.truth_body and the model's
/// sidecar `<model>.truth.yaml` (written by the teaching run: the model frame's pose in the
/// object's body), the localisation's position and yaw errors against the body's true pose at the
/// scan; with replay.container_body, whether the object ends inside the container and upright.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "clever/runner/skill.h"
#include "clever/sim/clever_sim.h"
#include "clever/skills/replay.h"

namespace clever::runner {

class ReplayCoordinator final : public Skill {
 public:
  static constexpr Mode kMode = static_cast<Mode>(5);

  /// Throws clever::InputError naming the `replay.*` key (or the file) for bad configuration.
  ReplayCoordinator(const scenario::Scenario& s, const sim::CleverSim& sim);

  [[nodiscard]] const char* name() const override { return "replay"; }
  SkillStatus BeginPeriod(const ControlInput& in, SkillHost& host, PeriodClaim& claim) override;
  SkillStatus EndPeriod(const ControlInput& in, bool has_arm, SkillHost& host,
                        ControlOutput& out) override;
  void OnHeadScan(const HeadScan& scan, const Pose2& p_W) override;
  void AddMetrics(std::map<std::string, double>& metrics) override;

  [[nodiscard]] const skills::Replay& replay() const { return replay_; }
  /// localisation.yaml (the model frame's pose found in the scan, the recognition's errors) in
  /// `dir`; nothing before a scan was localised. (The runner writes the scan itself.)
  void WriteOutputs(const std::string& dir) const;
  /// The truth the runner reads from the simulation for the metrics (see the file comment).
  [[nodiscard]] int truth_body() const { return truth_body_; }
  [[nodiscard]] int container_body() const { return container_body_; }
  [[nodiscard]] bool scan_taken() const { return scan_taken_; }
  void SetTruthAtScan(const Transform& X_WB) { X_WB_at_scan_ = X_WB; }
  /// The object's and container's true poses at the end of the run.
  void SetTruthAtEnd(const Transform& X_WB, const Transform& X_WC) {
    X_WB_end_ = X_WB;
    X_WC_end_ = X_WC;
  }

 private:
  scenario::ReplaySettings rs_;
  int truth_body_ = -1;
  int container_body_ = -1;
  std::optional<Transform> X_BO_;  ///< from the model's truth sidecar
  std::int64_t start_at_tick_ = 0;
  skills::Replay replay_;
  bool started_ = false;
  bool scan_taken_ = false;
  std::optional<Transform> X_WB_at_scan_;
  std::optional<Transform> X_WB_end_;
  std::optional<Transform> X_WC_end_;
};

}  // namespace clever::runner
