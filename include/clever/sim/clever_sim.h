#pragma once
/// The physics adapter: the one place that owns MuJoCo's model and data for the Clever robot.
/// Names of the robot's joints, actuators, sites and sensors are resolved to ids once, at load
/// (see models/README.md for the contract); the step loop reads and writes by index.
///
/// Frames: W world; P platform (body `base`, origin midway between the drive wheels on the floor);
/// S the F/T sensor site `ft_site`; TCP the site `tcp`.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "clever/core/types.h"
#include "clever/sim/mujoco_handles.h"

namespace clever::sim {

constexpr int kArmDof = 7;
using ArmVector = Eigen::Matrix<double, kArmDof, 1>;

/// Geometry read from the model, for the sensor models and bridges.
struct RobotGeometry {
  double wheel_radius_m = 0.0;
  double track_m = 0.0;  ///< distance between the wheel centres
  ArmVector q_min_rad = ArmVector::Zero();
  ArmVector q_max_rad = ArmVector::Zero();
  double gripper_max_opening_m = 0.0;  ///< per finger
};

/// Mass properties of everything distal of the F/T sensor (gripper, fingers and, when given, a
/// payload body), from the model's body_mass and body_ipos: the ground truth for payload
/// calibration.
struct DistalMassTruth {
  double mass_kg = 0.0;
  Eigen::Vector3d com_S_m = Eigen::Vector3d::Zero();  ///< centre of gravity in the sensor frame
  /// Inertia about the centre of gravity, in the sensor frame (zero from LoadBeyond).
  Eigen::Matrix3d inertia_c_S_kgm2 = Eigen::Matrix3d::Zero();
};

/// What a payload model (`total`: all that is distal of the sensor) carries beyond the arm's own
/// distal bodies (`own`): the difference of the two masses at their combined centre of gravity.
/// A difference below 1 g (no payload, or a calibration a little light) is no load.
DistalMassTruth LoadBeyond(const DistalMassTruth& total, const DistalMassTruth& own);

class CleverSim {
 public:
  /// Loads the model file and resolves the robot's names. `timestep_s` overrides the model's option
  /// when > 0. Throws clever::InputError for a missing file, bad MJCF, a missing name or an
  /// integrator other than Euler (Step() runs MuJoCo's split step, which integrates with Euler).
  CleverSim(const std::string& model_path, double timestep_s);

  [[nodiscard]] const mjModel* model() const { return model_.get(); }
  [[nodiscard]] const mjData* data() const { return data_.get(); }
  mjData* mutable_data() { return data_.get(); }
  [[nodiscard]] const std::string& model_path() const { return model_path_; }
  [[nodiscard]] const RobotGeometry& geometry() const { return geometry_; }

  /// Resets to the keyframe `home` if the model has one (else qpos0), then places the platform and
  /// arm, and computes the forward dynamics of that state with the servos holding it (their gravity
  /// and load feed-forward applied, as Step() applies them): the readings after Reset(), the F/T
  /// sensor's included, are those of the robot standing still at the start, not of an arm let go.
  /// Until the first Step(), SetCarriedLoad() and SetGripperOpening() recompute them (and the
  /// latter puts the fingers at the opening). The platform keeps the keyframe's height and tilt.
  /// A model's keyframe should be its rest state (tests/sim/start_at_rest_test.cc checks this).
  void Reset(const Pose2& base_pose_W, const ArmVector* arm_q_rad);
  /// A free body placed elsewhere than the keyframe has it (scenario `initial.objects`).
  struct BodyPlacement {
    std::string body;
    double x_m = 0.0;
    double y_m = 0.0;
    double yaw_rad = 0.0;
  };
  /// Reset() with free bodies moved: each keeps the keyframe's height and tilt, its origin goes to
  /// (x, y) and its heading to yaw (the keyframe's tilt turned about W's z). clever::InputError for
  /// a body that is not there or has no free joint.
  void Reset(const Pose2& base_pose_W, const ArmVector* arm_q_rad,
             const std::vector<BodyPlacement>& placements);
  /// Arm posture of the `home` keyframe (qpos0 of the arm joints when there is none).
  [[nodiscard]] ArmVector HomeArmQ() const;

  // --- readings (valid after Reset() or Step()) ---
  // Positions, poses, velocities (TcpLinearVelocity_W too), wheel encoders and contacts are of the
  // current instant (mj_step1's position and velocity stages); the acceleration-stage sensors (the
  // F/T and finger pad readings) are of the last step: one tick old (see Step()).
  [[nodiscard]] double time_s() const { return data_->time; }
  [[nodiscard]] std::array<double, 2> WheelEncoders_rad() const;  ///< left, right
  /// MuJoCo's ideal F/T reading: wrench the arm exerts on the gripper subtree, in S, torque about
  /// S.
  [[nodiscard]] Wrench FtIdeal_S() const;
  [[nodiscard]] Transform X_WS() const;
  [[nodiscard]] Transform X_WTcp() const;
  [[nodiscard]] Transform X_WBase() const;  ///< ground truth platform pose (3D)
  [[nodiscard]] Pose2 BaseTruePose_W() const;
  /// The platform's true velocity: speed in the W x-y plane and yaw rate (its free joint's
  /// velocities, read without a kinematics call).
  void BaseTrueVelocity_W(double* speed_mps, double* yaw_rate_radps) const;
  [[nodiscard]] ArmVector ArmQ_rad() const;
  [[nodiscard]] ArmVector ArmQd_radps() const;
  [[nodiscard]] Eigen::Vector3d TcpLinearVelocity_W() const;
  [[nodiscard]] Eigen::Vector3d TcpAngularVelocity_W() const;
  /// Both at once (one mj_objectVelocity).
  void TcpVelocity_W(Eigen::Vector3d* linear_W_mps, Eigen::Vector3d* angular_W_radps) const;
  [[nodiscard]] double GripperOpening_m() const;  ///< per finger
  /// The jaw servo's goal (per finger), moving towards the commanded opening at the jaw speed.
  [[nodiscard]] double GripperGoal_m() const { return jaw_goal_m_; }
  [[nodiscard]] std::array<double, 2> FingerForces_N() const;
  /// The body the gripper holds through a switched hold (see SetGripperOpening), or -1.
  [[nodiscard]] int HeldBody() const { return held_body_; }
  /// Its name ("" when none).
  [[nodiscard]] std::string HeldBodyName() const;
  /// Contacts of this instant between what is distal of the F/T sensor (the gripper's subtree and
  /// the held body) and anything else: the table under a grasped object, a finger on a wall. With
  /// none, the reading holds only the distal masses, the bias, noise and the operator's hand.
  /// Counted once per instant (a per-geom mask, remade when a hold switches), then cached.
  [[nodiscard]] int DistalExternalContacts() const;
  /// Ground truth of a body (id from BodyId()): its frame's origin in W and its velocity there.
  [[nodiscard]] Eigen::Vector3d BodyPosition_W(int body) const;
  [[nodiscard]] Eigen::Vector3d BodyLinearVelocity_W(int body) const;
  /// Ground truth of a body's centre of mass: its inertial frame (position xipos, orientation
  /// ximat) in W, and the linear and angular velocity of that frame in W.
  [[nodiscard]] Transform BodyComPose_W(int body) const;
  /// The body frame's pose in W (xpos, xmat) of the current instant.
  [[nodiscard]] Transform BodyPose_W(int body) const;
  /// The poses of every named body with a free joint (the objects of the scene), by name.
  [[nodiscard]] std::map<std::string, Transform> FreeBodyPoses_W() const;
  void BodyComVelocity_W(int body, Eigen::Vector3d* linear_W_mps,
                         Eigen::Vector3d* angular_W_radps) const;
  [[nodiscard]] DistalMassTruth DistalMass(const std::string& payload_body = "") const;

  // --- arm joint torques (of the forces the last Step() or Reset() applied) ---
  /// Each module's rated torque: its actuator's forcerange (the model must give a symmetric one).
  [[nodiscard]] const ArmVector& ArmTorqueLimit_Nm() const { return arm_torque_limit_Nm_; }
  /// The total torque each module's motor applied: its position servo (the stiffness term of the
  /// actuator and the derivative term, which acts through the joint damping) plus every
  /// feed-forward (gravity and Coriolis, velocity, carried load), clamped to the rated torque. Of
  /// the joint damping only the module's viscous friction (the model's numeric
  /// `arm_viscous_friction_Nms_per_rad`) is passive, a force the motor works against.
  [[nodiscard]] const ArmVector& ArmTorque_Nm() const { return arm_torque_Nm_; }
  /// What the servo and the feed-forward asked for before the clamp (|demand| > limit: saturated).
  [[nodiscard]] const ArmVector& ArmTorqueDemand_Nm() const { return arm_torque_demand_Nm_; }
  /// Contacts of this instant between an arm geom (contact bit 32: links, gripper, fingers) and
  /// the robot's platform, mast or head (bit 2) or the building (bit 8: floor, walls, pillars).
  [[nodiscard]] int ArmCollisionCount() const;

  // --- commands (held until changed) ---
  void SetArmGoal(const ArmVector& q_rad);
  /// Velocity feed-forward of the arm servos: the joints' viscous damping does not resist the
  /// commanded motion (a servo's velocity loop tracks the reference velocity). Zero holds still.
  void SetArmGoalVelocity(const ArmVector& qd_radps) { arm_qd_ref_ = qd_radps; }
  /// Raw wheel velocity setpoints of the drives' velocity actuators (turns the wheel servo off).
  void SetWheelVelocities(double left_radps, double right_radps);
  /// The wheel servo: each drive follows the integrated wheel angle of its commanded rate (velocity
  /// feed-forward plus a position loop of gain kWheelPositionGain_per_s on the encoder), so a
  /// standing platform holds its place against a push like a braked drive. Held until changed;
  /// applied at every Step(). Reset() puts the reference at the encoders' readings.
  void SetWheelRateCommand(double left_radps, double right_radps);
  static constexpr double kWheelPositionGain_per_s = 20.0;
  /// Commands the jaws (per-finger opening, clamped to the stroke). The jaw servo's goal moves
  /// there at kJawSpeed_mps with kJawAcceleration_mps2 (a PG 70's rated figures, models/README.md
  /// "Gripper"), starting from where the jaws are; closed on an object the jaws stop on it and
  /// press with the servo's force limit (the gripping force).
  ///
  /// Switched holds: a scene may tie a free body to the gripper with `connect` equalities (body1
  /// `gripper`, body2 the object). A hold switches on when the jaws, commanded to close, press on
  /// that body with at least kHoldEngageForce_N per finger, anchored where the object is relative
  /// to the gripper at that instant (no jump); a command that opens the jaws switches every hold
  /// off and the object is left to the pads' friction and gravity. Holds active in the model (a
  /// payload scene's block) start active after Reset().
  void SetGripperOpening(double per_finger_m);
  /// A slipping grasp (fault injection, issue 18): while on, every hold is off and none engages,
  /// and the jaws press with kSlipGripFraction of their gripping force, so a held object slides
  /// out under its weight; off gives the jaws their force back. Reset() turns it off.
  void SetGripSlipping(bool slipping);
  [[nodiscard]] bool grip_slipping() const { return grip_slipping_; }
  static constexpr double kSlipGripFraction = 0.05;
  /// Rated jaw speed and acceleration, per jaw: half of the Schunk PG 70's 83 mm/s and 320 mm/s^2
  /// for the opening between the jaws (models/README.md "Gripper" gives the source).
  static constexpr double kJawSpeed_mps = 0.0415;
  static constexpr double kJawAcceleration_mps2 = 0.16;
  /// Per-finger pad force above which closed jaws switch a hold on: half the rated jaw force
  /// (100 N); a jaw moving freely meets at most its damping, 400 N s/m x 41.5 mm/s = 17 N.
  static constexpr double kHoldEngageForce_N = 50.0;
  /// A command more than this beyond the jaws' opening opens (or closes) them.
  static constexpr double kJawCommandMargin_m = 1e-4;
  /// The servos' load data: mass and centre of gravity (in S) of what the gripper carries beyond
  /// the arm's own bodies, whose weight is already fed forward. Its weight is fed forward too, as
  /// an industrial arm does with the load data it is given (here: the payload model the user wrench
  /// is compensated with). A mass of 0 (the default) feeds nothing forward.
  void SetCarriedLoad(const DistalMassTruth& load_S);
  [[nodiscard]] const DistalMassTruth& carried_load() const { return carried_load_S_; }
  /// A hand's wrench at the TCP: force in W, moment in W about the TCP.
  void SetTcpWrench_W(const Eigen::Vector3d& force_W_N, const Eigen::Vector3d& moment_W_Nm);
  /// An extra world-frame force on a named body at its centre of mass (events, disturbances).
  [[nodiscard]] int BodyId(const std::string& name) const;
  /// A wrench on `body` (not the gripper: SetTcpWrench_W is the gripper's) at its centre of mass:
  /// force and moment in W (xfrc_applied). Held until changed; Reset() clears it.
  void SetBodyWrench_W(int body, const Eigen::Vector3d& force_W_N,
                       const Eigen::Vector3d& moment_W_Nm);

  /// One physics step on MuJoCo's split: the wheel servo, gravity and Coriolis feed-forward of the
  /// arm servos (bias forces of this instant; servo and feed-forward clamped to the rated torque),
  /// the operator wrench, then mj_step2 (forces, constraint solution, acceleration-stage sensors,
  /// integration) and mj_step1 of the new state (kinematics, cameras and lights, velocities,
  /// collisions, position- and velocity-stage sensors). So body, site and camera poses,
  /// velocities, wheel encoders and contacts are of the same instant as qpos; the F/T and finger
  /// force readings (acceleration stage) stay those of the step: one tick (1 ms) old, as a sampled
  /// sensor's reading is. A hold that switches on (or, in SetGripperOpening, off) remakes the
  /// instant's constraints (mj_step1 again), so the next step is the one mj_step would take.
  void Step();

  [[nodiscard]] int ArmQposAdr(int joint) const { return arm_qpos_adr_[joint]; }
  [[nodiscard]] int ArmDofAdr(int joint) const { return arm_dof_adr_[joint]; }
  [[nodiscard]] int tcp_site() const { return tcp_site_; }
  [[nodiscard]] int base_body() const { return base_body_; }
  [[nodiscard]] int gripper_body() const { return gripper_body_; }

 private:
  std::string model_path_;
  ModelPtr model_;
  DataPtr data_;
  RobotGeometry geometry_;

  int base_body_ = -1, base_qpos_adr_ = -1, base_dof_adr_ = -1;
  int gripper_body_ = -1, ft_site_ = -1, tcp_site_ = -1;
  int ft_force_adr_ = -1, ft_torque_adr_ = -1;
  int wheel_left_enc_adr_ = -1, wheel_right_enc_adr_ = -1;
  int wheel_left_act_ = -1, wheel_right_act_ = -1, gripper_act_ = -1;
  int finger_left_jnt_ = -1, finger_left_qpos_adr_ = -1, finger_right_qpos_adr_ = -1;
  int finger_left_force_adr_ = -1, finger_right_force_adr_ = -1;
  std::array<int, kArmDof> arm_jnt_{}, arm_qpos_adr_{}, arm_dof_adr_{}, arm_act_{};
  std::array<int, 2> head_dof_adr_{};  ///< pan, tilt
  int finger_left_geom_ = -1, finger_right_geom_ = -1;
  ArmVector arm_torque_limit_Nm_ = ArmVector::Zero();
  ArmVector arm_torque_Nm_ = ArmVector::Zero();
  ArmVector arm_torque_demand_Nm_ = ArmVector::Zero();
  /// The part of each arm joint's damping that is the servo's derivative term (the rest, the
  /// model's `arm_viscous_friction_Nms_per_rad`, is the module's passive friction).
  ArmVector arm_servo_damping_ = ArmVector::Zero();
  int home_key_ = -1;

  /// A switched hold: the connect equalities that tie `body` to the gripper.
  struct Hold {
    int body = -1;
    std::vector<int> eqs;
  };
  std::vector<Hold> holds_;
  std::vector<char> hold_engaging_;  ///< per hold, set by FindHoldsToEngage
  int held_body_ = -1;
  std::vector<char> gripper_subtree_geom_;  ///< per geom: on the gripper or a body below it
  std::vector<char> distal_geom_;           ///< the same, or on the held body
  mutable int distal_contacts_ = -1;  ///< DistalExternalContacts of this instant (-1: not yet)
  /// BaseTruePose_W's heading for the free joint's quaternion (w, x, y, z) it was computed from:
  /// the loop asks for the same instant's pose up to three times (operator, metrics, trajectory
  /// row), one atan2 each. Keyed on the quaternion's bits, so no state change can leave it stale.
  mutable std::array<std::uint64_t, 4> base_yaw_quat_bits_{0, 0, 0, 0};
  mutable double base_yaw_rad_ = 0.0;
  // The model's eq_active and eq_data, restored by Reset().
  std::vector<mjtByte> eq_active_initial_;
  std::vector<mjtNum> eq_data_initial_;
  double jaw_target_m_ = 0.0;  ///< commanded opening per finger
  double jaw_goal_m_ = 0.0;    ///< the servo's goal on its way there
  double jaw_goal_v_mps_ = 0.0;

  void FindHolds();
  // The per-geom masks of what is distal of the F/T sensor (see DistalExternalContacts).
  void FindDistalGeoms();
  // After eq_active changed: the held body and the distal mask.
  void OnHoldsChanged();
  /// Where the keyframe has the gripper and each body its active holds carry (relative to the
  /// gripper as if the connects were rigid, plus the sag in W that their stretch gives).
  struct HeldPlacement {
    Transform X_WG;
    struct Body {
      int body = -1;
      Transform X_GB_rigid;
      Eigen::Vector3d sag_W = Eigen::Vector3d::Zero();
    };
    std::vector<Body> bodies;
  };
  [[nodiscard]] HeldPlacement HeldPlacementOfKeyframe() const;
  // After Reset() moved the platform or the arm away from the keyframe: the held bodies go with
  // the gripper (at rest), so that a run may start a payload scene at any posture.
  void CarryHeldBodies(const HeldPlacement& key);
  // The jaw goal one timestep further towards the target (trapezoidal: speed and acceleration
  // limited, stopping at the target).
  void MoveJawGoal();
  // Marks the holds whose body the closing jaws press on (from the step's contacts and their
  // forces: after mj_step2, before mj_step1 replaces them); returns whether there is one.
  bool FindHoldsToEngage();
  // Switches the marked holds on, anchored at the poses of the new instant (after mj_step1).
  void EngageHolds();
  // Normal force of the contacts between a finger pad geom and the geoms of `body`.
  [[nodiscard]] double PadForceOn(int pad_geom, int body) const;

  // The forces Step() applies before mj_step2: the arm servos' feed-forward (bias forces, velocity
  // feed-forward, carried load) into qfrc_applied, clamped so that servo and feed-forward together
  // stay within each module's rated torque, and the hand's wrench into xfrc_applied.
  void ApplyForces();
  // Checks that arm actuator i is a position servo on its joint whose force this adapter can
  // compute (gear 1, fixed gain, affine bias, no activation) with a symmetric force limit; reads
  // the limit.
  void ResolveArmServo(int i);
  // Writes qfrc_applied of the arm dofs: the feed-forward, limited so that it and the servo's force
  // of the coming step together stay within the rated torque; records total and demand.
  void ClampArmTorques(const ArmVector& feed_forward_Nm);
  // mj_forward, ApplyForces() from its bias forces, mj_forward again: sensor data of the current
  // state as held by the servos, and the data complete for Step()'s mj_step2.
  void ForwardHeld();

  ArmVector arm_qd_ref_ = ArmVector::Zero();
  bool wheel_servo_ = false;
  std::array<double, 2> wheel_rate_cmd_radps_{};  ///< left, right
  std::array<double, 2> wheel_angle_ref_rad_{};
  DistalMassTruth carried_load_S_;
  bool stepped_since_reset_ = false;
  bool grip_slipping_ = false;
  double gripper_forcerange_N_[2] = {0.0, 0.0};  ///< the model's, restored when the slip ends
  Eigen::Vector3d tcp_force_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tcp_moment_W_ = Eigen::Vector3d::Zero();
};

}  // namespace clever::sim
