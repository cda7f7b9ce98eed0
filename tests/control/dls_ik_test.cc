#include "clever/control/dls_ik.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "clever/control/rotations.h"
#include "clever/core/error.h"
#include "test_chains.h"

namespace clever::control {
namespace {

using testing::AnthropomorphicChain;
using testing::AnthropomorphicHome;
using ::testing::HasSubstr;
using testing::PlanarChain;
using testing::RandomChain;
using testing::RandomConfiguration;
using ::testing::ThrowsMessage;

// Calls Solve once per control period until converged, out of reach, or `max_calls`.
DlsIk::Result SolveOverPeriods(const DlsIk& ik, const Transform& target, Eigen::VectorXd q,
                               int max_calls, int* calls = nullptr) {
  DlsIk::Result result;
  for (int c = 0; c < max_calls; ++c) {
    result = ik.Solve(target, q);
    EXPECT_LE((result.q - q).cwiseAbs().maxCoeff(), ik.params().max_joint_step_rad + 1e-12);
    EXPECT_TRUE(ik.chain().WithinLimits(result.q));
    q = result.q;
    if (calls) *calls = c + 1;
    if (result.converged || (result.clamped_to_reach && !result.step_limited)) break;
  }
  return result;
}

// The warm start of tracking: q perturbed by up to ±0.6 rad per joint, within the limits.
Eigen::VectorXd PerturbedStart(const SerialChain& chain, const Eigen::VectorXd& q, Rng& rng) {
  Eigen::VectorXd q0 = q;
  for (int i = 0; i < q0.size(); ++i) q0[i] += rng.Uniform(-0.6, 0.6);
  return chain.ClampToLimits(q0);
}

TEST(DlsIk, ReachesRandomReachableTargetsOnASevenJointChain) {
  // Targets from FK of random q; the start is that q perturbed by up to ±0.6 rad per joint (the
  // warm start of tracking). Tolerance asked: 1e-4 m / 1e-3 rad (the solver stops at 1e-5 m / 1e-4
  // rad).
  const SerialChain chain = RandomChain(2024);
  const DlsIk ik(chain, DlsIk::Params{});
  Rng rng(31, "ik_targets");
  int converged = 0;
  const int kTrials = 100;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Eigen::VectorXd q_true = RandomConfiguration(chain, rng, 0.8);
    const Eigen::VectorXd q0 = PerturbedStart(chain, q_true, rng);
    const Transform target = chain.ForwardKinematics(q_true);
    const DlsIk::Result result = SolveOverPeriods(ik, target, q0, 40);
    EXPECT_TRUE(result.converged) << "trial " << trial << "\n q_true = " << q_true.transpose()
                                  << "\n q0 = " << q0.transpose() << "\n errors "
                                  << result.position_error_m << " m, "
                                  << result.orientation_error_rad << " rad";
    EXPECT_LT(result.position_error_m, 1e-4) << "trial " << trial;
    EXPECT_LT(result.orientation_error_rad, 1e-3) << "trial " << trial;
    const Transform reached = chain.ForwardKinematics(result.q);
    EXPECT_LT((reached.p - target.p).norm(), 1e-4) << "trial " << trial;
    converged += result.converged ? 1 : 0;
  }
  EXPECT_EQ(converged, kTrials);
}

TEST(DlsIk, AChainLongerThanTheFixedCapacityReachesRandomReachableTargets) {
  // Up to 8 joints a Solve runs on fixed-capacity matrices; a 10-joint chain takes the same code on
  // heap matrices. The same targets as on the seven-joint chain (FK of random q, start perturbed).
  const SerialChain chain = RandomChain(2025, 10);
  ASSERT_EQ(chain.num_joints(), 10);
  const DlsIk ik(chain, DlsIk::Params{});
  Rng rng(32, "ik_targets_long");
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q_true = RandomConfiguration(chain, rng, 0.8);
    const Eigen::VectorXd q0 = PerturbedStart(chain, q_true, rng);
    const Transform target = chain.ForwardKinematics(q_true);
    const DlsIk::Result result = SolveOverPeriods(ik, target, q0, 40);
    EXPECT_TRUE(result.converged) << "trial " << trial << "\n q_true = " << q_true.transpose()
                                  << "\n q0 = " << q0.transpose();
    EXPECT_LT((chain.ForwardKinematics(result.q).p - target.p).norm(), 1e-4) << "trial " << trial;
  }
}

TEST(DlsIk, AnOutOfReachTargetIsClampedWithBoundedJointSteps) {
  // A target three reach bounds away: every call moves each joint by at most 0.25 rad, the solution
  // settles at the closest reachable pose, and says so.
  const SerialChain chain = RandomChain(77);
  DlsIk::Params params;
  params.task_weights << 1, 1, 1, 0, 0, 0;  // position only: the closest point is well defined
  const DlsIk ik(chain, params);
  Transform target;
  target.p = chain.FirstJointOrigin() + Eigen::Vector3d(3.0 * chain.ReachBound_m(), 0.0, 0.0);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(chain.num_joints(), 0.3);
  const double start_distance = (chain.ForwardKinematics(q).p - target.p).norm();
  DlsIk::Result result = ik.Solve(target, q);
  EXPECT_TRUE(result.clamped_to_reach);  // beyond the reach bound: known at once
  EXPECT_FALSE(result.converged);
  EXPECT_LE((result.q - q).cwiseAbs().maxCoeff(), 0.25 + 1e-12);
  result = SolveOverPeriods(ik, target, result.q, 200);
  EXPECT_TRUE(result.clamped_to_reach);
  EXPECT_LT(result.position_error_m, start_distance);
  // Settled: one more call barely moves.
  const DlsIk::Result again = ik.Solve(target, result.q);
  EXPECT_LT((again.q - result.q).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_NEAR(again.position_error_m, result.position_error_m, 1e-6);
}

TEST(DlsIk, ATargetInsideTheInnerHoleIsReportedAsOutOfReach) {
  // Two-link arm (0.5, 0.4): no point closer than l1 - l2 = 0.1 m to the base is reachable, though
  // the reach bound (0.9 m) does not exclude it. The solver folds the arm (q2 -> limit 3.1 rad, r =
  // sqrt(0.41 + 0.4 cos 3.1) ≈ 0.1002 m) and reports the stall as out of reach.
  const SerialChain chain = PlanarChain({0.5, 0.4});
  DlsIk::Params params;
  params.task_weights << 1, 1, 0, 0, 0, 0;
  const DlsIk ik(chain, params);
  Transform target;
  target.p = Eigen::Vector3d(0.05, 0.0, 0.0);
  const DlsIk::Result result = SolveOverPeriods(ik, target, Eigen::Vector2d(0.2, 1.5), 100);
  EXPECT_FALSE(result.converged);
  EXPECT_TRUE(result.clamped_to_reach);
  EXPECT_NEAR(result.position_error_m, std::sqrt(0.41 + 0.4 * std::cos(3.1)) - 0.05, 1e-4);
}

TEST(DlsIk, JointLimitsAreNeverViolated) {
  // Narrow limits (±0.6 rad) and targets from anywhere in a wider box: most are unreachable.
  const SerialChain chain = RandomChain(3, 7, 0.6);
  const DlsIk ik(chain, DlsIk::Params{});
  const SerialChain wide = RandomChain(3, 7, 2.5);
  Rng rng(4, "ik_limits");
  for (int trial = 0; trial < 30; ++trial) {
    const Transform target = wide.ForwardKinematics(RandomConfiguration(wide, rng));
    Eigen::VectorXd q = RandomConfiguration(chain, rng);
    for (int c = 0; c < 10; ++c) {
      const DlsIk::Result result = ik.Solve(target, q);
      ASSERT_TRUE(chain.WithinLimits(result.q))
          << "trial " << trial << " q = " << result.q.transpose();
      q = result.q;
    }
  }
}

TEST(DlsIk, TheNullSpaceTermPullsTowardThePreferredPostureWithoutMovingTheTip) {
  // 7 joints, 6D task: one redundant direction. Start on the target; q_pref elsewhere.
  const SerialChain chain = RandomChain(2024);
  Rng rng(8, "ik_null");
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q0 = RandomConfiguration(chain, rng, 0.6);
    DlsIk::Params params;
    params.q_pref_rad = q0 + Eigen::VectorXd::Constant(chain.num_joints(), 0.3);
    const DlsIk ik(chain, params);
    const Transform target = chain.ForwardKinematics(q0);
    Eigen::VectorXd q = q0;
    for (int c = 0; c < 10; ++c) {
      const DlsIk::Result result = ik.Solve(target, q);
      ASSERT_TRUE(result.converged) << "trial " << trial << " call " << c;
      q = result.q;
    }
    const Transform reached = chain.ForwardKinematics(q);
    EXPECT_LT((reached.p - target.p).norm(), 1e-4) << "trial " << trial;
    EXPECT_LT(RotationVector(reached.R * target.R.transpose()).norm(), 1e-3) << "trial " << trial;
    // The posture moved toward q_pref along the one free direction: the distance shrank.
    EXPECT_LT((q - params.q_pref_rad).norm(), (q0 - params.q_pref_rad).norm() - 1e-3)
        << "trial " << trial;
  }
}

TEST(DlsIk, WithoutAPreferredPostureAConvergedStartIsReturnedUnchanged) {
  const SerialChain chain = RandomChain(2024);
  const DlsIk ik(chain, DlsIk::Params{});
  const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(7, 0.2);
  const DlsIk::Result result = ik.Solve(chain.ForwardKinematics(q0), q0);
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(result.iterations, 0);
  EXPECT_EQ(result.q, q0);
}

TEST(DlsIk, PlanarWeightsSolveOnlyTheSelectedAxes) {
  // A planar 3-link arm (0.4, 0.3, 0.2) with task (x, y, ω_z): reach (0.5, 0.3) with heading 0.4
  // rad.
  const SerialChain chain = PlanarChain({0.4, 0.3, 0.2});
  DlsIk::Params params;
  params.task_weights << 1, 1, 0, 0, 0, 1;
  params.max_joint_step_rad = 3.0;
  const DlsIk ik(chain, params);
  Transform target;
  target.p = Eigen::Vector3d(0.5, 0.3, 0.7);  // z is not a task axis here: ignored
  target.R = RotationXYZ(0.4, 0.0, 0.4);      // only the z part (heading 0.4) is a task axis here
  const DlsIk::Result result = SolveOverPeriods(ik, target, Eigen::Vector3d(0.1, 0.5, 0.5), 5);
  ASSERT_TRUE(result.converged);
  const Transform reached = chain.ForwardKinematics(result.q);
  EXPECT_NEAR(reached.p.x(), 0.5, 1e-4);
  EXPECT_NEAR(reached.p.y(), 0.3, 1e-4);
  EXPECT_NEAR(result.q.sum(), 0.4, 1e-3);  // heading of a planar arm = sum of joint angles
}

TEST(DlsIk, AStartAtASingularityStillConverges) {
  // Two-link arm stretched (q2 = 0): J loses rank; the adaptive damping keeps the first steps
  // bounded.
  const SerialChain chain = PlanarChain({0.5, 0.4});
  DlsIk::Params params;
  params.task_weights << 1, 1, 0, 0, 0, 0;
  const DlsIk ik(chain, params);
  Transform target;
  target.p = Eigen::Vector3d(0.5, 0.3, 0.0);
  const DlsIk::Result result = SolveOverPeriods(ik, target, Eigen::Vector2d(0.0, 0.0), 20);
  EXPECT_TRUE(result.converged);
  EXPECT_LT(result.position_error_m, 1e-4);
}

// The arm's IK as the runner configures it: height and tilt first, the elbow kept bent, posture
// toward home, 0.25 rad per call (1 rad/s at 4 Hz).
DlsIk::Params ArmParams() {
  DlsIk::Params params;
  params.primary_axes = DlsIk::HeightAndTilt();
  params.elbow_joint = 3;
  params.q_pref_rad = AnthropomorphicHome();
  return params;
}

// The tilt error of R_tip against R_target: the x and y parts of the rotation vector.
double TiltError_rad(const Transform& target, const Transform& tip) {
  return RotationVector(target.R * tip.R.transpose()).head<2>().norm();
}

TEST(DlsIk, OutOfReachTheHeightAndTiltAreKeptAndOnlyThePlanarGoalIsGivenUp) {
  // The tool at home pushed 0.5 m further forward (1.31 m from the shoulder, which reaches 0.995 m)
  // and turned 0.3 rad in yaw, at home's height and tilt. With height and tilt first, the arm
  // stretches forward at the same height and tilt and reports the rest out of reach.
  const SerialChain chain = AnthropomorphicChain();
  const Eigen::VectorXd home = AnthropomorphicHome();
  const Transform X_home = chain.ForwardKinematics(home);
  Transform target = X_home;
  target.p.x() += 0.5;
  target.R = RotationXYZ(0.0, 0.0, 0.3) * X_home.R;
  const DlsIk ik(chain, ArmParams());
  const DlsIk::Result result = SolveOverPeriods(ik, target, home, 40);
  ASSERT_TRUE(result.clamped_to_reach);
  EXPECT_FALSE(result.converged);
  EXPECT_TRUE(result.primary_converged);
  const Transform reached = chain.ForwardKinematics(result.q);
  // Kept: within the solver's tolerances (1e-5 m, 1e-4 rad).
  EXPECT_LT(std::abs(reached.p.z() - target.p.z()), 1e-5);
  EXPECT_LT(TiltError_rad(target, reached), 1e-4);
  EXPECT_LT(result.primary_position_error_m, 1e-5);
  // Given up: the tool went forward as far as it can, short of the goal.
  EXPECT_GT(reached.p.x(), X_home.p.x() + 0.1);
  EXPECT_GT(result.position_error_m, 0.1);

  // One task level spreads the miss over every axis: the tool sinks (by 5.1 cm) and tilts.
  DlsIk::Params one_level = ArmParams();
  one_level.primary_axes = DlsIk::AxisSet{};
  const DlsIk::Result flat = SolveOverPeriods(DlsIk(chain, one_level), target, home, 40);
  const Transform flat_reached = chain.ForwardKinematics(flat.q);
  EXPECT_GT(target.p.z() - flat_reached.p.z(), 0.01);
}

TEST(DlsIk, TheGoalReducedToThePlanarPartKeepsHeightAndTiltExactly) {
  // Goal: tilted 0.2 rad about x and 0.1 rad about y, yaw 0.5. Reached: elsewhere in x, y, z and
  // in every angle. The reduced goal has the reached x, y and yaw and the goal's z and tilt.
  Transform goal;
  goal.R = RotationXYZ(0.0, 0.0, 0.5) * RotationXYZ(0.2, 0.1, 0.0);
  goal.p = Eigen::Vector3d(1.0, 0.2, 0.95);
  Transform reached;
  reached.R = RotationXYZ(0.0, 0.0, 0.3) * RotationXYZ(0.21, 0.09, 0.0);
  reached.p = Eigen::Vector3d(0.8, 0.1, 0.90);
  const Transform reduced = WithPlanarPartOf(goal, reached);
  EXPECT_EQ(reduced.p.x(), 0.8);
  EXPECT_EQ(reduced.p.y(), 0.1);
  EXPECT_EQ(reduced.p.z(), 0.95);
  // The same tilt: the reduced goal is the goal turned about the vertical only.
  const Eigen::Vector3d turn = RotationVector(reduced.R * goal.R.transpose());
  EXPECT_NEAR(turn.head<2>().norm(), 0.0, 1e-12);
  // And the reached yaw up to the tilt difference: where reached has the goal's tilt, exactly.
  EXPECT_NEAR(turn.z(), -0.2, 0.02);
  Transform reached_at_goal_tilt;
  reached_at_goal_tilt.R = RotationXYZ(0.0, 0.0, -0.2) * goal.R;
  reached_at_goal_tilt.p = reached.p;
  const Transform exact = WithPlanarPartOf(goal, reached_at_goal_tilt);
  EXPECT_LT((exact.R - reached_at_goal_tilt.R).norm(), 1e-12);
}

TEST(DlsIk, ThePostureTaskReturnsToThePreferredPostureWithoutMovingTheTip) {
  // Home's tool pose reached with another posture (the elbow swung out about the shoulder-wrist
  // line: the one redundant direction of a 6D task on 7 joints), then q_pref = home: the
  // posture goes back to home while the tool stays within the solver's tolerance.
  const SerialChain chain = AnthropomorphicChain();
  const Eigen::VectorXd home = AnthropomorphicHome();
  const Transform target = chain.ForwardKinematics(home);
  DlsIk::Params swung = ArmParams();
  swung.q_pref_rad = home;
  swung.q_pref_rad[0] += 0.6;
  swung.q_pref_rad[2] -= 0.6;
  Eigen::VectorXd q = home;
  for (int c = 0; c < 20; ++c) q = DlsIk(chain, swung).Solve(target, q).q;
  const double start_distance = (q - home).norm();
  ASSERT_GT(start_distance, 0.2) << "the elbow did not swing out";

  const DlsIk ik(chain, ArmParams());
  for (int c = 0; c < 40; ++c) {
    const DlsIk::Result result = ik.Solve(target, q);
    ASSERT_TRUE(result.converged) << "call " << c;
    EXPECT_LT((chain.ForwardKinematics(result.q).p - target.p).norm(), 1e-5) << "call " << c;
    q = result.q;
  }
  EXPECT_LT((q - home).norm(), 1e-3) << "from " << start_distance << " rad";
}

TEST(DlsIk, AToolPathPastTheReachNeverFlipsTheElbowThroughTheStraightArm) {
  // The tool goal moves 2 cm per call from home's tool pose, forward and to the side, 0.8 m (the
  // arm reaches about 0.25 m of it), then back: the arm stretches, stops bent at the elbow bound,
  // and comes back to home's side. Without the bound the same path carries the elbow through 0.
  const SerialChain chain = AnthropomorphicChain();
  const Eigen::VectorXd home = AnthropomorphicHome();
  const Transform X_home = chain.ForwardKinematics(home);
  const Eigen::Vector3d direction = Eigen::Vector3d(1.0, -0.6, 0.0).normalized();
  std::vector<Transform> path;
  for (int k = 0; k <= 40; ++k) path.push_back({X_home.R, X_home.p + 0.02 * k * direction});
  for (int k = 40; k >= 0; --k) path.push_back({X_home.R, X_home.p + 0.02 * k * direction});

  auto min_elbow = [&](const DlsIk& ik, Eigen::VectorXd* q_end) {
    Eigen::VectorXd q = home;
    double lowest = q[3];
    bool clamped = false;
    for (const Transform& target : path) {
      const DlsIk::Result result = ik.Solve(target, q);
      q = result.q;
      lowest = std::min(lowest, q[3]);
      clamped = clamped || result.clamped_to_reach;
    }
    EXPECT_TRUE(clamped) << "the path should leave the reach";
    *q_end = q;
    return lowest;
  };
  const DlsIk ik(chain, ArmParams());
  Eigen::VectorXd q_end;
  EXPECT_GE(min_elbow(ik, &q_end), ik.params().elbow_min_bend_rad - 1e-12);
  EXPECT_GT(q_end[3], 1.0) << "back at home's tool pose with the elbow bent as at home";
  EXPECT_LT((chain.ForwardKinematics(q_end).p - X_home.p).norm(), 1e-4);

  DlsIk::Params unbounded = ArmParams();
  unbounded.elbow_joint = -1;
  EXPECT_LT(min_elbow(DlsIk(chain, unbounded), &q_end), 0.0) << "the path does not test the bound";
}

TEST(DlsIk, AnElbowStartingInsideItsBoundIsNeverCarriedFurtherIn) {
  // Start at q4 = 0.1, inside the 0.3 rad bound, with a target beyond reach that pulls the arm
  // straight: the elbow may bend more, never less.
  const SerialChain chain = AnthropomorphicChain();
  Eigen::VectorXd q = AnthropomorphicHome();
  q[3] = 0.1;
  Transform target = chain.ForwardKinematics(q);
  target.p.x() += 0.3;
  const DlsIk ik(chain, ArmParams());
  for (int c = 0; c < 10; ++c) {
    const DlsIk::Result result = ik.Solve(target, q);
    EXPECT_GE(result.q[3], q[3] - 1e-12) << "call " << c;
    EXPECT_GE(result.q[3], 0.1 - 1e-12) << "call " << c;
    q = result.q;
  }
}

TEST(DlsIk, BadInputsGiveAStatusAndBadParamsThrow) {
  const SerialChain chain = PlanarChain({0.5, 0.4});
  const DlsIk ik(chain, DlsIk::Params{});
  EXPECT_EQ(ik.Solve(Transform{}, Eigen::Vector3d::Zero()).status, DlsIk::Status::kSizeMismatch);
  EXPECT_EQ(ik.Solve(Transform{}, Eigen::Vector2d(std::nan(""), 0)).status,
            DlsIk::Status::kNonFiniteInput);
  DlsIk::Params params;
  params.q_pref_rad = Eigen::Vector3d::Zero();
  EXPECT_THAT(
      [&] { DlsIk bad(chain, params); },
      ThrowsMessage<InputError>(HasSubstr("q_pref_rad has 3 entries, the chain has 2 joints")));
  params = DlsIk::Params{};
  params.max_joint_step_rad = 0.0;
  EXPECT_THAT([&] { DlsIk bad(chain, params); },
              ThrowsMessage<InputError>(HasSubstr("max_joint_step_rad")));
  params = DlsIk::Params{};
  params.elbow_joint = 2;
  EXPECT_THAT([&] { DlsIk bad(chain, params); },
              ThrowsMessage<InputError>(HasSubstr("elbow_joint is 2, the chain has 2 joints")));
  params.elbow_joint = 1;
  params.elbow_min_bend_rad = 3.2;  // beyond the ±3.1 rad limits
  EXPECT_THAT([&] { DlsIk bad(chain, params); },
              ThrowsMessage<InputError>(HasSubstr("no room on one side")));
}

}  // namespace
}  // namespace clever::control
