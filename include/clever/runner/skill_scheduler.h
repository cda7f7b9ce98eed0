#pragma once
/// Runs the skills of a run through the Skill interface in their fixed order (skill.h says when
/// each call comes), and keeps the one rule between them: at most one skill has the arm in a
/// control period.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "clever/runner/skill.h"

namespace clever::runner {

class SkillScheduler {
 public:
  /// The scheduler owns the skills; they are called in the order given.
  explicit SkillScheduler(std::vector<std::unique_ptr<Skill>> skills);

  void OnEvent(std::int64_t tick, const scenario::Event& event);
  /// Before the controllers. Afterwards has_arm() and released_arm() describe the period.
  [[nodiscard]] SkillStatus BeginPeriod(const ControlInput& in, SkillHost& host);
  /// After the controllers: the skill with the arm writes its goal and mode into `out`.
  [[nodiscard]] SkillStatus EndPeriod(const ControlInput& in, SkillHost& host, ControlOutput& out);
  [[nodiscard]] bool WantsPhysicsTicks() const;     ///< some skill wants OnPhysicsTick() now
  void OnPhysicsTick(const PhysicsSample& sample);  ///< to the skills that want it
  void AddMetrics(std::map<std::string, double>& metrics);
  /// The scan to the skill named `skill` (none of that name: nothing).
  void OnHeadScan(const std::string& skill, const HeadScan& scan, const Pose2& p_W);

  [[nodiscard]] bool has_arm() const {
    return arm_owner_ >= 0;
  }  ///< a skill has the arm this period
  /// The name of the skill that has the arm, or "" when the controllers have it.
  [[nodiscard]] std::string arm_owner() const;
  [[nodiscard]] bool released_arm() const {
    return released_;
  }  ///< a skill let go since the last period
  [[nodiscard]] std::size_t size() const { return skills_.size(); }

 private:
  std::vector<std::unique_ptr<Skill>> skills_;
  std::vector<PeriodClaim> claims_;
  int arm_owner_ = -1;
  bool released_ = false;
};

}  // namespace clever::runner
