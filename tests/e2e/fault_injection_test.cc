// Fault injection, the plausibility monitor and the safety envelope through the CLI (issue 18):
// what a run does with each, and that bad fault input is refused as any bad input is.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_util.h"

namespace clever::test {
namespace {

class FaultCli : public TempDirTest {
 protected:
  FaultCli() : TempDirTest("clever_faults_") {}

  static std::string Scenario(const std::string& name) {
    return std::string(kSourceDir) + "/scenarios/" + name;
  }
  [[nodiscard]] nlohmann::json Summary(const std::string& run) const {
    std::ifstream in(dir_ / run / "summary.json");
    return nlohmann::json::parse(in);
  }
  [[nodiscard]] CommandResult Run(const std::string& scenario, const std::string& run,
                                  const std::string& extra = "") const {
    return RunClever("run " + Scenario(scenario) + " --quiet --no-video --no-plot --out " +
                     Out(run) + " " + extra);
  }
};

TEST_F(FaultCli, WithTheMonitorOnTheArmFoldedOntoTheChassisIsStoppedAtTheFirstBlow) {
  const CommandResult on =
      Run("arm_into_chassis.yaml", "on", "--no-expect --set safety.monitor.enabled=true");
  ASSERT_EQ(on.exit_code, 0) << on.output;
  const CommandResult off = Run("arm_into_chassis.yaml", "off");
  ASSERT_EQ(off.exit_code, 0) << off.output;
  const auto m_on = Summary("on")["metrics"];
  const auto m_off = Summary("off")["metrics"];
  EXPECT_EQ(m_on["safety_stopped"].get<double>(), 1.0);
  EXPECT_EQ(m_off["safety_stopped"].get<double>(), 0.0);
  // Stopped, the arm holds where the blow found it instead of pressing on for five seconds.
  EXPECT_LT(m_on["arm_collision_steps"].get<double>(), 200.0);
  EXPECT_GT(m_off["arm_collision_steps"].get<double>(), 3000.0);
  EXPECT_LT(m_on["safety_stop_tcp_travel_m"].get<double>(), 0.01);
}

TEST_F(FaultCli, WithTheEnvelopeOnAJointPressingOnTheChassisAtItsRatedTorqueFailsTheRun) {
  const CommandResult r =
      Run("arm_into_chassis.yaml", "envelope", "--no-expect --set safety.envelope.enabled=true");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string failure = Summary("envelope")["failure"].get<std::string>();
  EXPECT_NE(failure.find("joint 6's torque demand above its rated torque for"), std::string::npos)
      << failure;
  EXPECT_NE(failure.find("above its limit 0.5 s"), std::string::npos) << failure;
}

TEST_F(FaultCli, AFaultedRunIsBitIdenticalWhenRepeated) {
  ASSERT_EQ(Run("faults/ft_noise_burst.yaml", "a").exit_code, 0);
  ASSERT_EQ(Run("faults/ft_noise_burst.yaml", "b").exit_code, 0);
  const std::string a = ReadFile(dir_ / "a" / "trajectory.csv");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, ReadFile(dir_ / "b" / "trajectory.csv"));
  // ... and another seed draws another burst.
  ASSERT_EQ(Run("faults/ft_noise_burst.yaml", "c", "--set seed=6 --no-expect").exit_code, 0);
  EXPECT_NE(a, ReadFile(dir_ / "c" / "trajectory.csv"));
}

TEST_F(FaultCli, ACrossedEnvelopeFailsTheRunNamingTheLimitTheValueAndTheTime) {
  // demo_push drives the platform at 0.3 m/s: an envelope of 0.25 m/s for the TCP is crossed.
  const CommandResult r =
      Run("demo_push.yaml", "fast", "--set safety.envelope.max_tcp_speed_mps=0.25");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto s = Summary("fast");
  EXPECT_FALSE(s["complete"].get<bool>());
  const std::string failure = s["failure"].get<std::string>();
  EXPECT_NE(failure.find("safety envelope crossed: TCP speed"), std::string::npos) << failure;
  EXPECT_NE(failure.find("above its limit 0.25 m/s at t = "), std::string::npos) << failure;
  EXPECT_TRUE(fs::exists(dir_ / "fast" / "trajectory.partial.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "fast" / "trajectory.csv"));
}

TEST_F(FaultCli, AnUnknownFaultOrAKeyOfAnotherKindIsBadInputNamingItsLine) {
  const std::string path = Out("bad.yaml");
  {
    std::ofstream f(path);
    f << "model: " << kSourceDir << "/models/clever.xml\n"
      << "duration_s: 1\n"
      << "faults:\n"
      << "  - {kind: ft_drfit, start_s: 0.5}\n";
  }
  CommandResult r = RunClever("validate " + path);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ft_drift"), std::string::npos) << r.output;  // did you mean
  {
    std::ofstream f(path);
    f << "model: " << kSourceDir << "/models/clever.xml\n"
      << "duration_s: 1\n"
      << "faults:\n"
      << "  - {kind: ft_drift, start_s: 0.5, joint: 3}\n";
  }
  r = RunClever("validate " + path);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("joint"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:4"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace clever::test
