#include "clever/control/dls_ik.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "clever/control/rotations.h"
#include "clever/core/error.h"
#include "test_chains.h"

namespace clever::control {
namespace {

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
    Eigen::VectorXd q0 = q_true;
    for (int i = 0; i < q0.size(); ++i) q0[i] += rng.Uniform(-0.6, 0.6);
    q0 = chain.ClampToLimits(q0);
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
}

}  // namespace
}  // namespace clever::control
