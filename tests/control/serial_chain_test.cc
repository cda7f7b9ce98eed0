#include "clever/control/serial_chain.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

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

TEST(SerialChain, PlanarTwoLinkForwardKinematicsIsTheTextbookFormula) {
  // l1 = 0.5, l2 = 0.4, q = (0.3, 0.9): tip = (l1 c1 + l2 c12, l1 s1 + l2 s12), heading q1 + q2.
  const SerialChain chain = PlanarChain({0.5, 0.4});
  const Eigen::Vector2d q(0.3, 0.9);
  const Transform X = chain.ForwardKinematics(q);
  EXPECT_NEAR(X.p.x(), 0.5 * std::cos(0.3) + 0.4 * std::cos(1.2), 1e-15);
  EXPECT_NEAR(X.p.y(), 0.5 * std::sin(0.3) + 0.4 * std::sin(1.2), 1e-15);
  EXPECT_NEAR(X.p.z(), 0.0, 1e-15);
  EXPECT_TRUE(X.R.isApprox(RotationXYZ(0, 0, 1.2), 1e-15));
}

TEST(SerialChain, PlanarTwoLinkManipulabilityIsL1L2SinQ2) {
  // For the x-y rows: det J = l1 l2 sin q2.
  const SerialChain chain = PlanarChain({0.5, 0.4});
  for (double q2 = -3.0; q2 <= 3.0; q2 += 0.25) {
    EXPECT_NEAR(
        chain.Manipulability(Eigen::Vector2d(0.4, q2), {true, true, false, false, false, false}),
        0.5 * 0.4 * std::abs(std::sin(q2)), 1e-14)
        << "q2 = " << q2;
  }
  // Two columns cannot span six rows.
  EXPECT_EQ(chain.Manipulability(Eigen::Vector2d(0.4, 1.0)), 0.0);
}

TEST(SerialChain, JacobianMatchesFiniteDifferencesOnARandomSevenJointChain) {
  const SerialChain chain = RandomChain(1234);
  Rng rng(99, "jacobian_fd");
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(chain, rng);
    const SerialChain::Jacobian6 J = chain.Jacobian(q);
    const double h = 1e-6;
    for (int i = 0; i < chain.num_joints(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Transform Xp = chain.ForwardKinematics(qp), Xm = chain.ForwardKinematics(qm);
      const Eigen::Vector3d v_fd = (Xp.p - Xm.p) / (2 * h);
      // Angular velocity from R(q + h) R(q - h)^T ≈ Exp(2 h ω).
      const Eigen::Vector3d w_fd = RotationVector(Xp.R * Xm.R.transpose()) / (2 * h);
      // Central differences: truncation O(h²) ≈ 1e-12, rounding ≈ 1e-16 / 1e-6 = 1e-10; allow 1e-8.
      EXPECT_NEAR((J.block<3, 1>(0, i) - v_fd).norm(), 0.0, 1e-8)
          << "trial " << trial << " joint " << i << " q = " << q.transpose();
      EXPECT_NEAR((J.block<3, 1>(3, i) - w_fd).norm(), 0.0, 1e-8)
          << "trial " << trial << " joint " << i;
    }
  }
}

TEST(SerialChain, TheJacobianIntoAFixedCapacityMatrixIsTheReturnedOneAndChecksItsSize) {
  const SerialChain chain = RandomChain(4321);
  Rng rng(98, "jacobian_into");
  const Eigen::VectorXd q = RandomConfiguration(chain, rng);
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 8> J(6, chain.num_joints());
  chain.Jacobian(q, J);
  EXPECT_EQ(SerialChain::Jacobian6(J), chain.Jacobian(q));  // the same computation, to the bit
  SerialChain::Jacobian6 wrong(6, chain.num_joints() - 1);
  EXPECT_THROW(chain.Jacobian(q, wrong), std::invalid_argument);
}

TEST(SerialChain, TheTipNeverLeavesTheReachBound) {
  const SerialChain chain = RandomChain(5);
  Rng rng(6, "reach");
  for (int i = 0; i < 200; ++i) {
    const Eigen::VectorXd q = RandomConfiguration(chain, rng);
    EXPECT_LE((chain.ForwardKinematics(q).p - chain.FirstJointOrigin()).norm(),
              chain.ReachBound_m() + 1e-12);
  }
}

TEST(SerialChain, LimitsAreClampedAndChecked) {
  const SerialChain chain = PlanarChain({0.5, 0.4});
  const Eigen::VectorXd clamped = chain.ClampToLimits(Eigen::Vector2d(4.0, -4.0));
  EXPECT_EQ(clamped[0], 3.1);
  EXPECT_EQ(clamped[1], -3.1);
  EXPECT_TRUE(chain.WithinLimits(clamped));
  EXPECT_FALSE(chain.WithinLimits(Eigen::Vector2d(0.0, 3.2)));
}

TEST(SerialChain, ConstructionRejectsBadJointsNamingThem) {
  RevoluteJoint good;
  RevoluteJoint zero_axis;
  zero_axis.axis_J = Eigen::Vector3d::Zero();
  EXPECT_THAT(
      [&] {
        SerialChain c({good, zero_axis});
      },
      ThrowsMessage<InputError>(HasSubstr("joints[1].axis_J must be a finite non-zero vector")));
  RevoluteJoint inverted = good;
  inverted.q_min_rad = 1.0;
  inverted.q_max_rad = -1.0;
  EXPECT_THAT([&] { SerialChain c({inverted}); },
              ThrowsMessage<InputError>(HasSubstr("joints[0].q_min_rad")));
  RevoluteJoint skewed = good;
  skewed.X_parent_joint.R(0, 1) = 0.5;
  EXPECT_THAT([&] { SerialChain c({skewed}); },
              ThrowsMessage<InputError>(HasSubstr("must be a rotation")));
  EXPECT_THAT([&] { SerialChain c({}); },
              ThrowsMessage<InputError>(HasSubstr("at least one joint")));
}

TEST(SerialChain, AWrongSizedConfigurationIsRejected) {
  const SerialChain chain = PlanarChain({0.5, 0.4});
  EXPECT_THAT(
      [&] {
        // Only the throw counts: no pose comes out of a wrong-sized q.
        static_cast<void>(chain.ForwardKinematics(Eigen::Vector3d::Zero()));
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("q has 3 entries, the chain has 2 joints")));
}

TEST(SerialChain, AxesAreNormalized) {
  RevoluteJoint joint;
  joint.axis_J = Eigen::Vector3d(0, 0, 2.0);
  const SerialChain chain({joint});
  EXPECT_EQ(chain.joints()[0].axis_J, Eigen::Vector3d::UnitZ());
}

}  // namespace
}  // namespace clever::control
