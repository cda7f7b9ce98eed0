// The replay skill end to end without physics: a synthetic scan of three cups (5 mm range noise)
// handed over as the head scan, the arm taken to follow the goals it is given exactly. The motion
// placed where the scanned cup is ends where the taught one says; a box is not recognised; a motion
// out of the arm's reach fails as unreachable; the jaws are commanded as taught.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "../perception/cup_scene.h"
#include "clever/core/error.h"
#include "clever/sim/arm_chain.h"
#include "clever/sim/clever_sim.h"
#include "clever/skills/replay.h"

namespace clever::skills {
namespace {

using perception::testing::CupScene;
using perception::testing::MakeCupScene;

std::string ModelPath() { return std::string(CLEVER_SOURCE_DIR) + "/models/clever.xml"; }

// The synthetic table stands about W's origin: the platform stands 0.62 m behind it.
const Pose2 kPlatform_W{-0.6, 0.0, 0.0};

Transform Pose(double x, double y, double z, double yaw_rad) {
  Transform X;
  X.p = Eigen::Vector3d(x, y, z);
  // the gripper pointing down (tool x to W's -z), turned by yaw
  X.R = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return X;
}

class ReplaySkill : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new CupScene(MakeCupScene(11));
    sim_ = new sim::CleverSim(ModelPath(), 0.0);
    sim_->Reset({0, 0, 0}, nullptr);
  }
  static void TearDownTestSuite() {
    delete scene_;
    delete sim_;
  }

  // Taught against the middle cup: above it, down, close, up (cup frame), then away (W).
  static TaughtMotion Motion(double away_x = -0.2) {
    const Transform X_WO = scene_->table.X_WO[1];
    TaughtMotion m;
    m.Append(TaughtMotion::Relative(0.0, "cup", X_WO, Pose(X_WO.p.x(), X_WO.p.y(), 0.95, 0), 0.05,
                                    "grasp"));
    m.Append(TaughtMotion::Relative(2.0, "cup", X_WO, Pose(X_WO.p.x(), X_WO.p.y(), 0.80, 0), 0.0,
                                    "grasp"));
    m.Append(TaughtMotion::Relative(3.0, "cup", X_WO, Pose(X_WO.p.x(), X_WO.p.y(), 0.92, 0), 0.0,
                                    "lift"));
    m.Append(TaughtMotion::Relative(5.0, kWorldFrame, Transform{}, Pose(away_x, -0.3, 0.92, 0), 0.0,
                                    "transfer"));
    return m;
  }

  static ReplayParams Params() {
    ReplayParams p;
    p.X_WO_guess = scene_->table.X_WO[1];
    p.X_WO_guess.p += Eigen::Vector3d(0.02, -0.02, 0.0);
    p.localiser.search_radius_m = 0.1;
    p.localiser.yaw_hypotheses = 12;
    return p;
  }

  // Runs the skill to its end: the arm at each goal by the next period, the scan handed over
  // when asked for. Returns the jaw commands in order.
  static std::vector<double> RunToEnd(Replay* r, const perception::PointCloud& scan_W) {
    const Transform X_WP = Replay::PlatformPose(kPlatform_W);
    const perception::PointCloud scan_P = scan_W.Transformed(X_WP.inverse(), "P");
    Replay::Input in;
    in.q = sim_->HomeArmQ();
    in.q_goal_prev = in.q;
    in.p_W = kPlatform_W;
    r->Start(in.q);
    std::vector<double> jaws;
    for (int k = 0; k < 400 && !r->finished(); ++k) {
      in.t_s = 0.25 * k;
      const Replay::Output out = r->Step(in);
      if (out.request_scan)
        r->OnScan(scan_P, X_WP.inverse() * scene_->table.p_scanner_W, kPlatform_W);
      if (out.gripper_command_m >= 0.0) jaws.push_back(out.gripper_command_m);
      in.q = out.q_goal;
      in.q_goal_prev = out.q_goal;
    }
    last_q_ = in.q;
    return jaws;
  }

  // The motion of Motion() with the poses it was taught at (the platform at kPlatform_W).
  static TaughtMotion MotionWithTaughtPoses() {
    TaughtMotion m = Motion();
    m.SetTaughtPlatformPose(kPlatform_W);
    m.SetTaughtFramePose("cup", scene_->table.X_WO[1]);
    return m;
  }

  // As RunToEnd with the platform starting at p_start and moving as commanded (a unicycle, each
  // period's command held for the period); the scan taken where it started. The platform's poses,
  // one a period, in `path`.
  static void RunMovingPlatform(Replay* r, const Pose2& p_start, std::vector<Pose2>* path) {
    const Transform X_WP = Replay::PlatformPose(p_start);
    const perception::PointCloud scan_P = scene_->table.scene_W.Transformed(X_WP.inverse(), "P");
    Replay::Input in;
    in.q = sim_->HomeArmQ();
    in.q_goal_prev = in.q;
    in.p_W = p_start;
    r->Start(in.q);
    const double T = 0.25;
    for (int k = 0; k < 800 && !r->finished(); ++k) {
      in.t_s = T * k;
      const Replay::Output out = r->Step(in);
      if (out.request_scan) r->OnScan(scan_P, X_WP.inverse() * scene_->table.p_scanner_W, p_start);
      in.q = out.q_goal;
      in.q_goal_prev = out.q_goal;
      const double phi_mid = in.p_W.phi_rad + 0.5 * out.v_rot_radps * T;
      in.p_W.x_m += out.v_lin_mps * T * std::cos(phi_mid);
      in.p_W.y_m += out.v_lin_mps * T * std::sin(phi_mid);
      in.p_W.phi_rad += out.v_rot_radps * T;
      path->push_back(in.p_W);
    }
  }

  static CupScene* scene_;
  static sim::CleverSim* sim_;
  static ReplayArm last_q_;
};
CupScene* ReplaySkill::scene_ = nullptr;
sim::CleverSim* ReplaySkill::sim_ = nullptr;
ReplayArm ReplaySkill::last_q_ = ReplayArm::Zero();

TEST_F(ReplaySkill, TheMotionPlacedWhereTheCupIsEndsWhereTheTaughtOneSays) {
  Replay r(Params(), Motion(), sim::BuildArmChain(*sim_), scene_->model_O);
  const std::vector<double> jaws = RunToEnd(&r, scene_->table.scene_W);
  ASSERT_EQ(r.phase(), ReplayPhase::kDone) << ToString(r.failure());
  ASSERT_TRUE(r.localisation()->recognised());
  EXPECT_LT((r.X_WO().p - scene_->table.X_WO[1].p).norm(), 0.005);
  // The last waypoint (W) reached through the IK, in W.
  const Transform X_WT = Replay::PlatformPose(kPlatform_W) *
                         sim::BuildArmChain(*sim_).ForwardKinematics(Eigen::VectorXd(last_q_));
  EXPECT_LT((X_WT.p - Eigen::Vector3d(-0.2, -0.3, 0.92)).norm(), 0.002);
  // Open at the start, closed when taught.
  ASSERT_EQ(jaws.size(), 2u);
  EXPECT_DOUBLE_EQ(jaws[0], 0.05);
  EXPECT_DOUBLE_EQ(jaws[1], 0.0);
}

TEST_F(ReplaySkill, ABoxWhereTheCupShouldBeIsNotRecognisedAndTheArmStays) {
  // A scan of a box of the cup's size standing where the middle cup stood, nothing else.
  Rng rng(5, "box");
  const Transform& X_WB = scene_->table.X_WO[1];
  const perception::PointCloud box_W = perception::ScanView(
      perception::SampleSurface(perception::BoxShape{}, 4000, rng).Transformed(X_WB, "W"),
      scene_->table.p_scanner_W, 0.005, rng);
  Replay r(Params(), Motion(), sim::BuildArmChain(*sim_), scene_->model_O);
  (void)RunToEnd(&r, box_W);
  EXPECT_EQ(r.phase(), ReplayPhase::kFailed);
  EXPECT_EQ(r.failure(), ReplayFailure::kNotRecognised);
  EXPECT_EQ(last_q_, sim_->HomeArmQ());
}

TEST_F(ReplaySkill, AMotionOutOfTheArmsReachFailsAsUnreachable) {
  Replay r(Params(), Motion(/*away_x=*/1.5), sim::BuildArmChain(*sim_), scene_->model_O);
  (void)RunToEnd(&r, scene_->table.scene_W);
  EXPECT_EQ(r.phase(), ReplayPhase::kFailed);
  EXPECT_EQ(r.failure(), ReplayFailure::kUnreachable);
}

TEST_F(ReplaySkill, MovingThePlatformNeedsTheTaughtPoses) {
  ReplayParams p = Params();
  p.move_platform = true;
  EXPECT_THROW((void)Replay(p, Motion(), sim::BuildArmChain(*sim_), scene_->model_O), InputError);
}

// The platform 15 cm farther back and 12 cm to the right of where the motion was taught, its drive
// toward the table bounded at 10 cm: driven straight, the cup stays farther from the arm than
// taught. With turns of up to 15 degrees allowed, the platform turns toward the cup first, drives,
// and after the cup's part of the motion drives back and turns back to where it stood.
TEST_F(ReplaySkill, ThePlatformTurnsTowardACupItsDriveCannotBringNearAndComesBackToWhereItStood) {
  const Pose2 p_start{-0.75, -0.12, 0.0};
  ReplayParams p = Params();
  p.move_platform = true;
  p.max_drive_m = 0.10;

  Replay straight(p, MotionWithTaughtPoses(), sim::BuildArmChain(*sim_), scene_->model_O);
  std::vector<Pose2> straight_path;
  RunMovingPlatform(&straight, p_start, &straight_path);
  ASSERT_TRUE(straight.localisation() && straight.localisation()->recognised());
  EXPECT_EQ(straight.object_turn_rad(), 0.0);
  EXPECT_NEAR(straight.object_drive_m(), 0.10, 1e-12);  // at the bound

  p.max_turn_deg = 15.0;
  Replay r(p, MotionWithTaughtPoses(), sim::BuildArmChain(*sim_), scene_->model_O);
  std::vector<Pose2> path;
  RunMovingPlatform(&r, p_start, &path);
  ASSERT_EQ(r.phase(), ReplayPhase::kDone) << ToString(r.failure());
  // Toward the cup (to the left), within the bound; the first joint's advance within its bound.
  EXPECT_GT(r.object_turn_rad(), 0.0);
  EXPECT_LE(r.object_turn_rad(), 15.0 * kPi / 180.0 + 1e-12);
  const double j1_x = sim::BuildArmChain(*sim_).FirstJointOrigin().x();
  const double advance =
      std::cos(r.object_turn_rad()) * (j1_x + r.object_drive_m()) - j1_x;  // j1 on P's x axis
  EXPECT_LE(advance, 0.10 + 1e-9);
  // The motion as placed nearer to what the arm did when taught than from the straight drive.
  EXPECT_LT(r.placement_mismatch_m(), straight.placement_mismatch_m());
  // The platform turned by the turn chosen, then came back to where it stood.
  double largest_turn = 0.0;
  for (const Pose2& q : path) largest_turn = std::max(largest_turn, q.phi_rad - p_start.phi_rad);
  EXPECT_NEAR(largest_turn, r.object_turn_rad(), 0.004);
  EXPECT_NEAR(path.back().x_m, p_start.x_m, 0.004);
  EXPECT_NEAR(path.back().y_m, p_start.y_m, 0.004);
  EXPECT_NEAR(path.back().phi_rad, p_start.phi_rad, 0.004);
}

TEST_F(ReplaySkill, ACupTheStraightDriveBringsToItsTaughtDistanceIsReachedWithoutATurn) {
  ReplayParams p = Params();
  p.move_platform = true;
  p.max_turn_deg = 15.0;
  Replay r(p, MotionWithTaughtPoses(), sim::BuildArmChain(*sim_), scene_->model_O);
  std::vector<Pose2> path;
  RunMovingPlatform(&r, Pose2{-0.70, 0.0, 0.0}, &path);
  ASSERT_EQ(r.phase(), ReplayPhase::kDone) << ToString(r.failure());
  EXPECT_EQ(r.object_turn_rad(), 0.0);
  EXPECT_NEAR(r.object_drive_m(), 0.10, 0.01);  // the cup 10 cm farther than taught
  for (const Pose2& q : path) EXPECT_EQ(q.phi_rad, 0.0);
}

}  // namespace
}  // namespace clever::skills
