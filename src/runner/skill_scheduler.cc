#include "clever/runner/skill_scheduler.h"

#include <sstream>

namespace clever::runner {

SkillScheduler::SkillScheduler(std::vector<std::unique_ptr<Skill>> skills)
    : skills_(std::move(skills)), claims_(skills_.size()) {}

void SkillScheduler::OnEvent(std::int64_t tick, const scenario::Event& event) {
  for (auto& skill : skills_) skill->OnEvent(tick, event);
}

SkillStatus SkillScheduler::BeginPeriod(const ControlInput& in, SkillHost& host) {
  arm_owner_ = -1;
  released_ = false;
  for (std::size_t i = 0; i < skills_.size(); ++i) {
    claims_[i] = PeriodClaim{};
    if (arm_owner_ >= 0)
      claims_[i].arm_taken_by = skills_[static_cast<std::size_t>(arm_owner_)]->name();
    SkillStatus status = skills_[i]->BeginPeriod(in, host, claims_[i]);
    if (!status.ok()) return status;
    released_ = released_ || claims_[i].released_arm;
    if (!claims_[i].has_arm) continue;
    if (arm_owner_ >= 0) {
      std::ostringstream why;
      why << "skills " << skills_[static_cast<std::size_t>(arm_owner_)]->name() << " and "
          << skills_[i]->name() << " both claim the arm at t = " << in.t_s << " s";
      return SkillStatus::Fail(why.str());
    }
    arm_owner_ = static_cast<int>(i);
  }
  return SkillStatus::Ok();
}

SkillStatus SkillScheduler::EndPeriod(const ControlInput& in, SkillHost& host, ControlOutput& out) {
  for (std::size_t i = 0; i < skills_.size(); ++i) {
    SkillStatus status = skills_[i]->EndPeriod(in, claims_[i].has_arm, host, out);
    if (!status.ok()) return status;
  }
  return SkillStatus::Ok();
}

bool SkillScheduler::WantsPhysicsTicks() const {
  for (const auto& skill : skills_) {
    if (skill->WantsPhysicsTicks()) return true;
  }
  return false;
}

void SkillScheduler::OnPhysicsTick(const PhysicsSample& sample) {
  for (auto& skill : skills_) {
    if (skill->WantsPhysicsTicks()) skill->OnPhysicsTick(sample);
  }
}

void SkillScheduler::AddMetrics(std::map<std::string, double>& metrics) {
  for (auto& skill : skills_) skill->AddMetrics(metrics);
}

void SkillScheduler::OnHeadScan(const std::string& skill, const HeadScan& scan, const Pose2& p_W) {
  for (auto& s : skills_) {
    if (skill == s->name()) s->OnHeadScan(scan, p_W);
  }
}

std::string SkillScheduler::arm_owner() const {
  return arm_owner_ >= 0 ? skills_[static_cast<std::size_t>(arm_owner_)]->name() : "";
}

}  // namespace clever::runner
