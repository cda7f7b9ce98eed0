#include "clever/runner/skill_scheduler.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace clever::runner {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

/// Records the payload models it is given.
class FakeHost final : public SkillHost {
 public:
  void SetPayloadModel(const calibration::PayloadParams& p) override { set.push_back(p.mass_kg); }
  [[nodiscard]] const calibration::PayloadParams& payload_model() const override { return payload; }
  void RequestHeadScan(const std::string& skill, const scenario::HeadScanSettings&) override {
    scans.push_back(skill);
  }
  calibration::PayloadParams payload;
  std::vector<std::string> scans;
  std::vector<double> set;
};

/// Takes the arm on control ticks [from, to) and writes a recognisable goal and mode; logs calls.
class FakeSkill final : public Skill {
 public:
  FakeSkill(std::string name, std::int64_t from, std::int64_t to, std::vector<std::string>* log)
      : name_(std::move(name)), from_(from), to_(to), log_(log) {}
  [[nodiscard]] const char* name() const override { return name_.c_str(); }
  void OnEvent(std::int64_t tick, const scenario::Event&) override {
    log_->push_back(name_ + ".event@" + std::to_string(tick));
  }
  SkillStatus BeginPeriod(const ControlInput& in, SkillHost& host, PeriodClaim& claim) override {
    log_->push_back(name_ + ".begin");
    taken_by = claim.arm_taken_by != nullptr ? claim.arm_taken_by : "";
    claim.has_arm = in.tick >= from_ && in.tick < to_;
    claim.released_arm = had_ && !claim.has_arm;
    had_ = claim.has_arm;
    if (claim.has_arm) host.SetPayloadModel(calibration::PayloadParams{});
    if (fail_at_ == in.tick) return SkillStatus::Fail(name_ + " gave up");
    return SkillStatus::Ok();
  }
  SkillStatus EndPeriod(const ControlInput&, bool has_arm, SkillHost&,
                        ControlOutput& out) override {
    log_->push_back(name_ + ".end" + (has_arm ? "(arm)" : ""));
    if (has_arm) {
      out.q_goal.setConstant(static_cast<double>(from_));
      out.mode = static_cast<Mode>(7);
    }
    return SkillStatus::Ok();
  }
  [[nodiscard]] bool WantsPhysicsTicks() const override { return wants_ticks; }
  void OnPhysicsTick(const PhysicsSample& s) override { last_tick = s.tick; }
  bool wants_ticks = true;
  void AddMetrics(std::map<std::string, double>& m) override { m[name_ + "_ran"] = 1.0; }
  std::int64_t fail_at_ = -1;
  std::int64_t last_tick = -1;
  std::string taken_by;  ///< the claim's arm_taken_by at the last BeginPeriod

 private:
  std::string name_;
  std::int64_t from_, to_;
  std::vector<std::string>* log_;
  bool had_ = false;
};

ControlInput At(std::int64_t tick) {
  ControlInput in;
  in.tick = tick;
  in.t_s = static_cast<double>(tick) * 0.001;
  return in;
}

struct Fixture {
  std::vector<std::string> log;
  FakeHost host;
  FakeSkill* a = nullptr;
  FakeSkill* b = nullptr;
  std::unique_ptr<SkillScheduler> scheduler;
  Fixture(std::int64_t a_from, std::int64_t a_to, std::int64_t b_from, std::int64_t b_to) {
    std::vector<std::unique_ptr<Skill>> skills;
    skills.push_back(std::make_unique<FakeSkill>("a", a_from, a_to, &log));
    skills.push_back(std::make_unique<FakeSkill>("b", b_from, b_to, &log));
    a = static_cast<FakeSkill*>(skills[0].get());
    b = static_cast<FakeSkill*>(skills[1].get());
    scheduler = std::make_unique<SkillScheduler>(std::move(skills));
  }
};

TEST(SkillScheduler, CallsEverySkillInOrderBeginThenEnd) {
  Fixture f(0, 0, 0, 0);
  ASSERT_TRUE(f.scheduler->BeginPeriod(At(0), f.host).ok());
  ControlOutput out;
  ASSERT_TRUE(f.scheduler->EndPeriod(At(0), f.host, out).ok());
  EXPECT_THAT(f.log, ElementsAre("a.begin", "b.begin", "a.end", "b.end"));
  EXPECT_FALSE(f.scheduler->has_arm());
  EXPECT_EQ(f.scheduler->arm_owner(), "");
}

TEST(SkillScheduler, GivesTheArmToTheClaimingSkillAndItsGoalReachesTheOutput) {
  Fixture f(0, 0, 250, 750);
  ASSERT_TRUE(f.scheduler->BeginPeriod(At(250), f.host).ok());
  EXPECT_TRUE(f.scheduler->has_arm());
  EXPECT_EQ(f.scheduler->arm_owner(), "b");
  ControlOutput out;
  ASSERT_TRUE(f.scheduler->EndPeriod(At(250), f.host, out).ok());
  EXPECT_EQ(out.q_goal[0], 250.0);
  EXPECT_EQ(static_cast<int>(out.mode), 7);
  EXPECT_THAT(f.log, ElementsAre("a.begin", "b.begin", "a.end", "b.end(arm)"));
  EXPECT_EQ(f.host.set.size(), 1u);  // the skill changed the payload model through the host
}

TEST(SkillScheduler, ReportsTheReleaseInThePeriodAfterTheSkillLetsGo) {
  Fixture f(0, 500, 0, 0);
  ControlOutput out;
  for (std::int64_t tick : {0, 250}) {
    ASSERT_TRUE(f.scheduler->BeginPeriod(At(tick), f.host).ok());
    EXPECT_TRUE(f.scheduler->has_arm());
    EXPECT_FALSE(f.scheduler->released_arm());
    ASSERT_TRUE(f.scheduler->EndPeriod(At(tick), f.host, out).ok());
  }
  ASSERT_TRUE(f.scheduler->BeginPeriod(At(500), f.host).ok());
  EXPECT_FALSE(f.scheduler->has_arm());
  EXPECT_TRUE(f.scheduler->released_arm());
  ASSERT_TRUE(f.scheduler->EndPeriod(At(500), f.host, out).ok());
  ASSERT_TRUE(f.scheduler->BeginPeriod(At(750), f.host).ok());
  EXPECT_FALSE(f.scheduler->released_arm());
}

TEST(SkillScheduler, TwoSkillsClaimingTheArmFailTheRunNamingBoth) {
  Fixture f(0, 1000, 250, 1000);
  ASSERT_TRUE(f.scheduler->BeginPeriod(At(0), f.host).ok());
  const SkillStatus s = f.scheduler->BeginPeriod(At(250), f.host);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.failure, HasSubstr("a and b both claim the arm at t = 0.25 s"));
}

TEST(SkillScheduler, TellsALaterSkillWhichSkillAlreadyHasTheArmThisPeriod) {
  Fixture f(0, 500, 1000, 1000);
  ASSERT_TRUE(f.scheduler->BeginPeriod(At(250), f.host).ok());
  EXPECT_EQ(f.a->taken_by, "");
  EXPECT_EQ(f.b->taken_by, "a");  // b can wait for a instead of claiming the arm too
  ControlOutput out;
  ASSERT_TRUE(f.scheduler->EndPeriod(At(250), f.host, out).ok());
  ASSERT_TRUE(f.scheduler->BeginPeriod(At(500), f.host).ok());
  EXPECT_EQ(f.b->taken_by, "");
}

TEST(SkillScheduler, ASkillsFailureStopsThePeriodWithItsCause) {
  Fixture f(0, 0, 0, 0);
  f.a->fail_at_ = 250;
  const SkillStatus s = f.scheduler->BeginPeriod(At(250), f.host);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.failure, "a gave up");
  EXPECT_THAT(f.log, ElementsAre("a.begin"));  // b is not asked after a failed
}

TEST(SkillScheduler, PhysicsTicksReachOnlyTheSkillsThatWantThem) {
  Fixture f(0, 0, 0, 0);
  f.a->wants_ticks = false;
  EXPECT_TRUE(f.scheduler->WantsPhysicsTicks());
  PhysicsSample sample;
  sample.tick = 7;
  f.scheduler->OnPhysicsTick(sample);
  EXPECT_EQ(f.a->last_tick, -1);
  EXPECT_EQ(f.b->last_tick, 7);
  f.b->wants_ticks = false;
  EXPECT_FALSE(f.scheduler->WantsPhysicsTicks());
}

TEST(SkillScheduler, PassesEventsPhysicsTicksAndMetricsToEverySkill) {
  Fixture f(0, 0, 0, 0);
  f.scheduler->OnEvent(42, scenario::Event{});
  PhysicsSample sample;
  sample.tick = 43;
  f.scheduler->OnPhysicsTick(sample);
  std::map<std::string, double> m;
  f.scheduler->AddMetrics(m);
  EXPECT_THAT(f.log, ElementsAre("a.event@42", "b.event@42"));
  EXPECT_EQ(f.a->last_tick, 43);
  EXPECT_EQ(f.b->last_tick, 43);
  EXPECT_EQ(m.size(), 2u);
  EXPECT_EQ(m.count("a_ran") + m.count("b_ran"), 2u);
}

}  // namespace
}  // namespace clever::runner
