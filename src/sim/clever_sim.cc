#include "clever/sim/clever_sim.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "clever/core/error.h"

namespace clever::sim {

CleverSim::CleverSim(const std::string& model_path, double timestep_s)
    : model_path_(model_path), model_(LoadModel(model_path)) {
  mjModel* m = model_.get();
  if (timestep_s > 0) m->opt.timestep = timestep_s;
  const auto& f = model_path_;
  // Step() runs MuJoCo's split step (mj_step2, then mj_step1 of the new state); mj_step2 integrates
  // with semi-implicit Euler whatever the option says, so any other integrator would silently
  // become Euler.
  if (m->opt.integrator != mjINT_EULER) {
    throw InputError(f, 0, "option integrator",
                     std::string("expected the Euler integrator (the adapter steps with "
                                 "mj_step1/mj_step2, which integrate with Euler only), got ") +
                         (m->opt.integrator == mjINT_RK4 ? "RK4" : "implicit"));
  }
  data_.reset(mj_makeData(m));

  base_body_ = RequireId(m, mjOBJ_BODY, "base", f);
  const int base_joint = RequireId(m, mjOBJ_JOINT, "base_free", f);
  if (m->jnt_type[base_joint] != mjJNT_FREE)
    throw InputError(f, 0, "", "joint 'base_free' must be a free joint");
  base_qpos_adr_ = m->jnt_qposadr[base_joint];
  base_dof_adr_ = m->jnt_dofadr[base_joint];
  gripper_body_ = RequireId(m, mjOBJ_BODY, "gripper", f);
  ft_site_ = RequireId(m, mjOBJ_SITE, "ft_site", f);
  tcp_site_ = RequireId(m, mjOBJ_SITE, "tcp", f);
  ft_force_adr_ = m->sensor_adr[RequireId(m, mjOBJ_SENSOR, "ft_force", f)];
  ft_torque_adr_ = m->sensor_adr[RequireId(m, mjOBJ_SENSOR, "ft_torque", f)];
  wheel_left_enc_adr_ = m->sensor_adr[RequireId(m, mjOBJ_SENSOR, "wheel_left_pos", f)];
  wheel_right_enc_adr_ = m->sensor_adr[RequireId(m, mjOBJ_SENSOR, "wheel_right_pos", f)];
  wheel_left_act_ = RequireId(m, mjOBJ_ACTUATOR, "wheel_left_vel", f);
  wheel_right_act_ = RequireId(m, mjOBJ_ACTUATOR, "wheel_right_vel", f);
  gripper_act_ = RequireId(m, mjOBJ_ACTUATOR, "gripper_act", f);
  head_dof_adr_ = {m->jnt_dofadr[RequireId(m, mjOBJ_JOINT, "pan", f)],
                   m->jnt_dofadr[RequireId(m, mjOBJ_JOINT, "tilt", f)]};
  const int finger_left = RequireId(m, mjOBJ_JOINT, "finger_left_joint", f);
  finger_left_jnt_ = finger_left;
  finger_left_qpos_adr_ = m->jnt_qposadr[finger_left];
  finger_right_qpos_adr_ = m->jnt_qposadr[RequireId(m, mjOBJ_JOINT, "finger_right_joint", f)];
  finger_left_force_adr_ = m->sensor_adr[RequireId(m, mjOBJ_SENSOR, "finger_left_force", f)];
  finger_right_force_adr_ = m->sensor_adr[RequireId(m, mjOBJ_SENSOR, "finger_right_force", f)];
  finger_left_geom_ = RequireId(m, mjOBJ_GEOM, "finger_left_geom", f);
  finger_right_geom_ = RequireId(m, mjOBJ_GEOM, "finger_right_geom", f);
  for (int i = 0; i < kArmDof; ++i) {
    const int j = RequireId(m, mjOBJ_JOINT, "arm_j" + std::to_string(i + 1), f);
    if (m->jnt_type[j] != mjJNT_HINGE) {
      throw InputError(f, 0, "arm_j" + std::to_string(i + 1), "expected a hinge joint");
    }
    arm_jnt_[i] = j;
    arm_qpos_adr_[i] = m->jnt_qposadr[j];
    arm_dof_adr_[i] = m->jnt_dofadr[j];
    arm_act_[i] = RequireId(m, mjOBJ_ACTUATOR, "arm_a" + std::to_string(i + 1), f);
    ResolveArmServo(i);
    geometry_.q_min_rad[i] = m->jnt_limited[j] ? m->jnt_range[2 * j] : -kPi;
    geometry_.q_max_rad[i] = m->jnt_limited[j] ? m->jnt_range[2 * j + 1] : kPi;
  }
  const int wl_body = RequireId(m, mjOBJ_BODY, "wheel_left", f);
  const int wr_body = RequireId(m, mjOBJ_BODY, "wheel_right", f);
  const int wl_geom = RequireId(m, mjOBJ_GEOM, "wheel_left_geom", f);
  geometry_.wheel_radius_m = m->geom_size[3 * wl_geom];
  home_key_ = mj_name2id(m, mjOBJ_KEY, "home");
  geometry_.gripper_max_opening_m =
      m->jnt_limited[finger_left] ? m->jnt_range[2 * finger_left + 1] : 0.05;

  // The track from the wheel positions in the platform frame at the model's reference
  // configuration.
  mj_kinematics(m, data_.get());
  const Transform X_WB = X_WBase();
  const Eigen::Vector3d pl = X_WB.inverse() * Eigen::Vector3d(data_->xpos + 3 * wl_body);
  const Eigen::Vector3d pr = X_WB.inverse() * Eigen::Vector3d(data_->xpos + 3 * wr_body);
  geometry_.track_m = std::abs(pl.y() - pr.y());
  if (geometry_.wheel_radius_m <= 0 || geometry_.track_m <= 0) {
    throw InputError(f, 0, "", "cannot read wheel radius and track from the model");
  }
  FindHolds();
  FindDistalGeoms();
  Reset(Pose2{}, nullptr);
}

void CleverSim::FindDistalGeoms() {
  const mjModel* m = model_.get();
  gripper_subtree_geom_.assign(static_cast<std::size_t>(m->ngeom), 0);
  for (int g = 0; g < m->ngeom; ++g) {
    int b = m->geom_bodyid[g];
    while (b > 0 && b != gripper_body_) b = m->body_parentid[b];
    gripper_subtree_geom_[static_cast<std::size_t>(g)] = b == gripper_body_ ? 1 : 0;
  }
  distal_geom_ = gripper_subtree_geom_;
}

void CleverSim::OnHoldsChanged() {
  const mjModel* m = model_.get();
  held_body_ = -1;
  for (const Hold& h : holds_) {
    if (m->eq_active[h.eqs.front()]) {
      held_body_ = h.body;
      break;
    }
  }
  distal_geom_ = gripper_subtree_geom_;
  if (held_body_ >= 0) {
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] == held_body_) distal_geom_[static_cast<std::size_t>(g)] = 1;
    }
  }
  distal_contacts_ = -1;
}

void CleverSim::FindHolds() {
  const mjModel* m = model_.get();
  for (int e = 0; e < m->neq; ++e) {
    if (m->eq_type[e] != mjEQ_CONNECT || m->eq_obj1id[e] != gripper_body_) continue;
    const int body = m->eq_obj2id[e];
    const int jnt = body > 0 ? m->body_jntadr[body] : -1;
    if (jnt < 0 || m->jnt_type[jnt] != mjJNT_FREE) {
      const char* eq_name = mj_id2name(m, mjOBJ_EQUALITY, e);
      throw InputError(model_path_, 0, eq_name ? eq_name : "",
                       "a connect from the gripper must hold a free body (a switched hold)");
    }
    auto it = std::find_if(holds_.begin(), holds_.end(),
                           [body](const Hold& h) { return h.body == body; });
    if (it == holds_.end()) it = holds_.insert(holds_.end(), Hold{body, {}});
    it->eqs.push_back(e);
  }
  hold_engaging_.assign(holds_.size(), 0);
  eq_active_initial_.assign(m->eq_active, m->eq_active + m->neq);
  eq_data_initial_.assign(m->eq_data, m->eq_data + static_cast<std::ptrdiff_t>(m->neq) * mjNEQDATA);
}

void CleverSim::ResolveArmServo(int i) {
  const mjModel* m = model_.get();
  const int a = arm_act_[i];
  const std::string name = "arm_a" + std::to_string(i + 1);
  if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != arm_jnt_[i] ||
      m->actuator_gear[6 * a] != 1.0 || m->actuator_dyntype[a] != mjDYN_NONE ||
      m->actuator_gaintype[a] != mjGAIN_FIXED || m->actuator_biastype[a] != mjBIAS_AFFINE) {
    throw InputError(model_path_, 0, name,
                     "expected a position servo (gear 1, fixed gain, affine bias) on arm_j" +
                         std::to_string(i + 1));
  }
  const double lo = m->actuator_forcerange[2 * a], hi = m->actuator_forcerange[2 * a + 1];
  if (!m->actuator_forcelimited[a] || !(hi > 0) || lo != -hi) {
    throw InputError(model_path_, 0, name,
                     "expected forcelimited with a symmetric forcerange (the module's rated "
                     "torque), got " +
                         std::to_string(lo) + " " + std::to_string(hi));
  }
  arm_torque_limit_Nm_[i] = hi;
  // The joint damping is the modules' viscous friction plus the servo's derivative term; only the
  // friction is passive (see ClampArmTorques).
  const int dof = arm_dof_adr_[i];
  double friction = 0.0;
  const int numeric = mj_name2id(m, mjOBJ_NUMERIC, "arm_viscous_friction_Nms_per_rad");
  if (numeric >= 0) {
    if (m->numeric_size[numeric] != kArmDof) {
      throw InputError(
          model_path_, 0, "arm_viscous_friction_Nms_per_rad",
          "expected 7 values (one per arm joint), got " + std::to_string(m->numeric_size[numeric]));
    }
    friction = m->numeric_data[m->numeric_adr[numeric] + i];
  }
  if (!(friction >= 0.0) || friction > m->dof_damping[dof]) {
    throw InputError(model_path_, 0, "arm_viscous_friction_Nms_per_rad",
                     "expected a friction between 0 and arm_j" + std::to_string(i + 1) +
                         "'s damping " + std::to_string(m->dof_damping[dof]) + ", got " +
                         std::to_string(friction));
  }
  arm_servo_damping_[i] = m->dof_damping[dof] - friction;
}

ArmVector CleverSim::HomeArmQ() const {
  ArmVector q;
  const mjtNum* src = home_key_ >= 0 ? model_->key_qpos + home_key_ * model_->nq : model_->qpos0;
  for (int i = 0; i < kArmDof; ++i) q[i] = src[arm_qpos_adr_[i]];
  return q;
}

void CleverSim::Reset(const Pose2& base_pose_W, const ArmVector* arm_q_rad) {
  Reset(base_pose_W, arm_q_rad, {});
}

void CleverSim::Reset(const Pose2& base_pose_W, const ArmVector* arm_q_rad,
                      const std::vector<BodyPlacement>& placements) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  if (home_key_ >= 0) {
    mj_resetDataKeyframe(m, d, home_key_);
  } else {
    mj_resetData(m, d);
  }
  // The holds as the model has them (switching changed eq_active and the anchors).
  std::copy(eq_active_initial_.begin(), eq_active_initial_.end(), m->eq_active);
  std::copy(eq_data_initial_.begin(), eq_data_initial_.end(), m->eq_data);
  SetGripSlipping(false);
  OnHoldsChanged();
  jaw_target_m_ = jaw_goal_m_ = d->ctrl[gripper_act_];
  jaw_goal_v_mps_ = 0.0;
  mj_kinematics(m, d);
  const HeldPlacement key_gripper_pose = HeldPlacementOfKeyframe();
  // Place the platform: keep the keyframe's height and orientation (the tilt at which the platform
  // rests on its wheels and casters; the keyframes have no yaw), set x, y and turn it by the yaw.
  mjtNum* q = d->qpos + base_qpos_adr_;
  q[0] = base_pose_W.x_m;
  q[1] = base_pose_W.y_m;
  const mjtNum yaw[4] = {std::cos(base_pose_W.phi_rad / 2), 0, 0,
                         std::sin(base_pose_W.phi_rad / 2)};
  mjtNum rest[4];
  mju_copy4(rest, q + 3);
  mju_normalize4(rest);
  mju_mulQuat(q + 3, yaw, rest);
  const ArmVector arm = arm_q_rad ? *arm_q_rad : HomeArmQ();
  for (int i = 0; i < kArmDof; ++i) {
    d->qpos[arm_qpos_adr_[i]] = arm[i];
  }
  for (const BodyPlacement& p : placements) {
    const int b = BodyId(p.body);
    const int j = m->body_jntadr[b];
    if (j < 0 || m->jnt_type[j] != mjJNT_FREE) {
      throw InputError(model_path_, 0, p.body, "a placed body needs a free joint");
    }
    mjtNum* bq = d->qpos + m->jnt_qposadr[j];
    // The keyframe's tilt kept: its heading removed, then the placement's put on.
    mjtNum key[4];
    mju_copy4(key, bq + 3);
    mju_normalize4(key);
    const double key_yaw = std::atan2(2.0 * (key[0] * key[3] + key[1] * key[2]),
                                      1.0 - 2.0 * (key[2] * key[2] + key[3] * key[3]));
    const double turn = p.yaw_rad - key_yaw;
    const mjtNum q_turn[4] = {std::cos(turn / 2), 0, 0, std::sin(turn / 2)};
    bq[0] = p.x_m;
    bq[1] = p.y_m;
    mju_mulQuat(bq + 3, q_turn, key);
  }
  CarryHeldBodies(key_gripper_pose);
  SetArmGoal(arm);
  arm_qd_ref_.setZero();
  SetWheelVelocities(0, 0);
  tcp_force_W_.setZero();
  tcp_moment_W_.setZero();
  stepped_since_reset_ = false;
  ForwardHeld();
}

CleverSim::HeldPlacement CleverSim::HeldPlacementOfKeyframe() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  HeldPlacement out;
  out.X_WG = TransformFromMj(d->xpos + 3 * gripper_body_, d->xmat + 9 * gripper_body_);
  for (const Hold& h : holds_) {
    if (!m->eq_active[h.eqs.front()]) continue;
    // The keyframe holds the body where its connects, stretched by its weight, let it rest: the
    // mean of the anchors' separation in W is that sag, the same in W at any posture.
    Eigen::Vector3d sag_W = Eigen::Vector3d::Zero();
    const Transform X_WB = TransformFromMj(d->xpos + 3 * h.body, d->xmat + 9 * h.body);
    for (const int e : h.eqs) {
      const mjtNum* data = m->eq_data + static_cast<std::ptrdiff_t>(e) * mjNEQDATA;
      const Eigen::Vector3d on_gripper_W = out.X_WG * Eigen::Vector3d(data[0], data[1], data[2]);
      const Eigen::Vector3d on_body_W = X_WB * Eigen::Vector3d(data[3], data[4], data[5]);
      sag_W += (on_body_W - on_gripper_W) / static_cast<double>(h.eqs.size());
    }
    Transform X_WB_rigid = X_WB;
    X_WB_rigid.p -= sag_W;
    out.bodies.push_back({h.body, out.X_WG.inverse() * X_WB_rigid, sag_W});
  }
  return out;
}

void CleverSim::CarryHeldBodies(const HeldPlacement& key) {
  if (key.bodies.empty()) return;
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_kinematics(m, d);
  const Transform X_WG = TransformFromMj(d->xpos + 3 * gripper_body_, d->xmat + 9 * gripper_body_);
  if (X_WG.p == key.X_WG.p && X_WG.R == key.X_WG.R) return;  // the keyframe's own placement
  for (const auto& held : key.bodies) {
    const Transform X_WB = X_WG * held.X_GB_rigid;
    const int jnt = m->body_jntadr[held.body];
    mjtNum* q = d->qpos + m->jnt_qposadr[jnt];
    const Eigen::Vector3d p = X_WB.p + held.sag_W;
    const Eigen::Quaterniond quat(X_WB.R);
    q[0] = p.x();
    q[1] = p.y();
    q[2] = p.z();
    q[3] = quat.w();
    q[4] = quat.x();
    q[5] = quat.y();
    q[6] = quat.z();
    mju_zero(d->qvel + m->jnt_dofadr[jnt], 6);
  }
}

void CleverSim::ForwardHeld() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  // The first pass gives the kinematics and the bias forces of this state, which the servos' feed-
  // forward needs; the second computes accelerations, constraint forces and sensors with the servos
  // holding, as the first Step()'s mj_step2 will. A single mj_forward would leave the arm without
  // its gravity feed-forward (qfrc_applied is zero after a reset): the arm in free fall, and the
  // F/T sensor reading about nothing of the weight below it. mj_forward leaves everything that
  // mj_step1 computes (and the acceleration stage besides), so the first Step()'s mj_step2 starts
  // from a complete state.
  mj_forward(m, d);
  ApplyForces();
  mj_forward(m, d);
  distal_contacts_ = -1;
  wheel_rate_cmd_radps_ = {0.0, 0.0};
  wheel_angle_ref_rad_ = WheelEncoders_rad();
}

std::array<double, 2> CleverSim::WheelEncoders_rad() const {
  return {data_->sensordata[wheel_left_enc_adr_], data_->sensordata[wheel_right_enc_adr_]};
}

Wrench CleverSim::FtIdeal_S() const {
  Wrench w;
  for (int i = 0; i < 3; ++i) {
    w.force_N[i] = data_->sensordata[ft_force_adr_ + i];
    w.torque_Nm[i] = data_->sensordata[ft_torque_adr_ + i];
  }
  return w;
}

Transform CleverSim::X_WS() const {
  return TransformFromMj(data_->site_xpos + 3 * ft_site_, data_->site_xmat + 9 * ft_site_);
}
Transform CleverSim::X_WTcp() const {
  return TransformFromMj(data_->site_xpos + 3 * tcp_site_, data_->site_xmat + 9 * tcp_site_);
}
Transform CleverSim::X_WBase() const {
  return TransformFromMj(data_->xpos + 3 * base_body_, data_->xmat + 9 * base_body_);
}

void CleverSim::BaseTrueVelocity_W(double* speed_mps, double* yaw_rate_radps) const {
  // A free joint's linear velocity is in W; its angular velocity in the body frame, whose z is
  // the vertical to within the platform's tilt (below 0.1 degree, models/README.md).
  const mjtNum* v = data_->qvel + base_dof_adr_;
  *speed_mps = std::sqrt(v[0] * v[0] + v[1] * v[1]);
  *yaw_rate_radps = v[5];
}

Pose2 CleverSim::BaseTruePose_W() const {
  const mjtNum* q = data_->qpos + base_qpos_adr_;
  const double w = q[3], x = q[4], y = q[5], z = q[6];
  // Compared bit for bit (a signed zero gives a signed heading); the initial all-zero key holds
  // atan2(0, 1) = 0, its own heading.
  std::array<std::uint64_t, 4> bits{};
  static_assert(sizeof(bits) == 4 * sizeof(mjtNum));
  std::memcpy(bits.data(), q + 3, sizeof(bits));
  if (bits != base_yaw_quat_bits_) {
    base_yaw_quat_bits_ = bits;
    base_yaw_rad_ = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  }
  return Pose2{q[0], q[1], base_yaw_rad_};
}

ArmVector CleverSim::ArmQ_rad() const {
  ArmVector q;
  for (int i = 0; i < kArmDof; ++i) q[i] = data_->qpos[arm_qpos_adr_[i]];
  return q;
}

ArmVector CleverSim::ArmQd_radps() const {
  ArmVector qd;
  for (int i = 0; i < kArmDof; ++i) qd[i] = data_->qvel[arm_dof_adr_[i]];
  return qd;
}

Eigen::Vector3d CleverSim::TcpLinearVelocity_W() const {
  mjtNum v[6];
  mj_objectVelocity(model_.get(), data_.get(), mjOBJ_SITE, tcp_site_, v, 0);
  return {v[3], v[4], v[5]};
}

Eigen::Vector3d CleverSim::TcpAngularVelocity_W() const {
  mjtNum v[6];
  mj_objectVelocity(model_.get(), data_.get(), mjOBJ_SITE, tcp_site_, v, 0);
  return {v[0], v[1], v[2]};
}

void CleverSim::TcpVelocity_W(Eigen::Vector3d* linear_W_mps,
                              Eigen::Vector3d* angular_W_radps) const {
  mjtNum v[6];
  mj_objectVelocity(model_.get(), data_.get(), mjOBJ_SITE, tcp_site_, v, 0);
  *linear_W_mps = {v[3], v[4], v[5]};
  *angular_W_radps = {v[0], v[1], v[2]};
}

double CleverSim::GripperOpening_m() const { return data_->qpos[finger_left_qpos_adr_]; }

Eigen::Vector3d CleverSim::BodyPosition_W(int body) const {
  return Eigen::Vector3d(data_->xpos + 3 * body);
}

Eigen::Vector3d CleverSim::BodyLinearVelocity_W(int body) const {
  mjtNum v[6];
  mj_objectVelocity(model_.get(), data_.get(), mjOBJ_BODY, body, v, 0);
  return {v[3], v[4], v[5]};
}

Transform CleverSim::BodyComPose_W(int body) const {
  Transform X;
  X.p = Eigen::Vector3d(data_->xipos + 3 * body);
  X.R = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(data_->ximat + 9 * body);
  return X;
}

Transform CleverSim::BodyPose_W(int body) const {
  Transform X;
  X.p = Eigen::Vector3d(data_->xpos + 3 * body);
  X.R = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * body);
  return X;
}

std::map<std::string, Transform> CleverSim::FreeBodyPoses_W() const {
  const mjModel* m = model_.get();
  std::map<std::string, Transform> out;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_FREE) continue;
    const int b = m->jnt_bodyid[j];
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (name != nullptr) out[name] = BodyPose_W(b);
  }
  return out;
}

void CleverSim::BodyComVelocity_W(int body, Eigen::Vector3d* linear_W_mps,
                                  Eigen::Vector3d* angular_W_radps) const {
  mjtNum v[6];
  mj_objectVelocity(model_.get(), data_.get(), mjOBJ_BODY, body, v, 0);
  *angular_W_radps = Eigen::Vector3d(v[0], v[1], v[2]);
  *linear_W_mps = Eigen::Vector3d(v[3], v[4], v[5]);
}

void CleverSim::SetBodyWrench_W(int body, const Eigen::Vector3d& force_W_N,
                                const Eigen::Vector3d& moment_W_Nm) {
  if (body <= 0 || body >= model_->nbody || body == gripper_body_)
    throw InputError("SetBodyWrench_W: body " + std::to_string(body) +
                     " is the world, the gripper or not in the model");
  mjtNum* xf = data_->xfrc_applied + 6 * body;
  for (int i = 0; i < 3; ++i) {
    xf[i] = force_W_N[i];
    xf[3 + i] = moment_W_Nm[i];
  }
}

std::string CleverSim::HeldBodyName() const {
  const int b = HeldBody();
  const char* name = b >= 0 ? mj_id2name(model_.get(), mjOBJ_BODY, b) : nullptr;
  return name != nullptr ? name : "";
}

int CleverSim::DistalExternalContacts() const {
  if (distal_contacts_ >= 0) return distal_contacts_;
  const mjData* d = data_.get();
  int n = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    n += distal_geom_[static_cast<std::size_t>(c.geom1)] !=
         distal_geom_[static_cast<std::size_t>(c.geom2)];
  }
  distal_contacts_ = n;
  return n;
}

double CleverSim::PadForceOn(int pad_geom, int body) const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  double sum = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool pair = (c.geom1 == pad_geom && m->geom_bodyid[c.geom2] == body) ||
                      (c.geom2 == pad_geom && m->geom_bodyid[c.geom1] == body);
    if (!pair || c.efc_address < 0) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    sum += f[0];
  }
  return sum;
}

bool CleverSim::FindHoldsToEngage() {
  if (grip_slipping_ || holds_.empty() ||
      !(jaw_target_m_ < GripperOpening_m() - kJawCommandMargin_m))
    return false;
  const mjModel* m = model_.get();
  bool any = false;
  for (std::size_t i = 0; i < holds_.size(); ++i) {
    const Hold& h = holds_[i];
    const bool engage = !m->eq_active[h.eqs.front()] &&
                        PadForceOn(finger_left_geom_, h.body) >= kHoldEngageForce_N &&
                        PadForceOn(finger_right_geom_, h.body) >= kHoldEngageForce_N;
    hold_engaging_[i] = engage ? 1 : 0;
    any = any || engage;
  }
  return any;
}

void CleverSim::EngageHolds() {
  mjModel* m = model_.get();
  const mjData* d = data_.get();
  for (std::size_t i = 0; i < holds_.size(); ++i) {
    if (!hold_engaging_[i]) continue;
    hold_engaging_[i] = 0;
    const Hold& h = holds_[i];
    // Anchor each connect where the object is now: its anchor on the gripper (eq_data 0-2, in the
    // gripper frame) expressed in the object's frame (eq_data 3-5), so the constraint starts with
    // no violation.
    const int g = gripper_body_, b = h.body;
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WG(d->xmat + 9 * g);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * b);
    const Eigen::Vector3d p_WG(d->xpos + 3 * g), p_WB(d->xpos + 3 * b);
    for (const int e : h.eqs) {
      mjtNum* data = m->eq_data + static_cast<std::ptrdiff_t>(e) * mjNEQDATA;
      const Eigen::Vector3d anchor_W = p_WG + R_WG * Eigen::Vector3d(data[0], data[1], data[2]);
      const Eigen::Vector3d anchor_B = R_WB.transpose() * (anchor_W - p_WB);
      for (int k = 0; k < 3; ++k) data[3 + k] = anchor_B[k];
      m->eq_active[e] = 1;
    }
  }
  OnHoldsChanged();
}

void CleverSim::MoveJawGoal() {
  const double dt = model_->opt.timestep;
  const double a = kJawAcceleration_mps2;
  const double e = jaw_target_m_ - jaw_goal_m_;
  if (e == 0.0 && jaw_goal_v_mps_ == 0.0) return;
  // The fastest speed from which the goal still stops at the target, within the jaw speed.
  const double v_des = std::copysign(std::min(kJawSpeed_mps, std::sqrt(2.0 * a * std::abs(e))), e);
  jaw_goal_v_mps_ += std::clamp(v_des - jaw_goal_v_mps_, -a * dt, a * dt);
  jaw_goal_m_ += jaw_goal_v_mps_ * dt;
  if ((jaw_target_m_ - jaw_goal_m_) * e <= 0.0) {  // reached (or passed) the target
    jaw_goal_m_ = jaw_target_m_;
    jaw_goal_v_mps_ = 0.0;
  }
  data_->ctrl[gripper_act_] = jaw_goal_m_;
}

std::array<double, 2> CleverSim::FingerForces_N() const {
  return {data_->sensordata[finger_left_force_adr_], data_->sensordata[finger_right_force_adr_]};
}

int CleverSim::BodyId(const std::string& name) const {
  return RequireId(model_.get(), mjOBJ_BODY, name, model_path_);
}

DistalMassTruth CleverSim::DistalMass(const std::string& payload_body) const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  double mass = 0;
  Eigen::Vector3d moment_W = Eigen::Vector3d::Zero();
  std::vector<int> bodies;
  auto add = [&](int b) {
    mass += m->body_mass[b];
    moment_W += m->body_mass[b] * Eigen::Vector3d(d->xipos + 3 * b);
    bodies.push_back(b);
  };
  for (int b = 0; b < m->nbody; ++b) {
    // Is b in the gripper subtree?
    int a = b;
    while (a > 0 && a != gripper_body_) a = m->body_parentid[a];
    if (a == gripper_body_) add(b);
  }
  if (!payload_body.empty()) add(BodyId(payload_body));
  DistalMassTruth t;
  t.mass_kg = mass;
  const Eigen::Vector3d com_W = moment_W / mass;
  t.com_S_m = X_WS().inverse() * com_W;
  // Each body's principal inertia turned into W, moved to the common centre of gravity (parallel
  // axes), then turned into S.
  Eigen::Matrix3d I_W = Eigen::Matrix3d::Zero();
  for (const int b : bodies) {
    const Eigen::Matrix3d R =
        Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->ximat + 9 * b);
    const Eigen::Vector3d r = Eigen::Vector3d(d->xipos + 3 * b) - com_W;
    I_W += R * Eigen::Vector3d(m->body_inertia + 3 * b).asDiagonal() * R.transpose() +
           m->body_mass[b] * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  const Eigen::Matrix3d R_WS = X_WS().R;
  t.inertia_c_S_kgm2 = R_WS.transpose() * I_W * R_WS;
  return t;
}

int CleverSim::ArmCollisionCount() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  constexpr int kArmBit = 32, kPlatformOrBuilding = 2 | 8;
  int n = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    const bool arm1 = (m->geom_contype[g1] & kArmBit) != 0;
    const bool arm2 = (m->geom_contype[g2] & kArmBit) != 0;
    n += (arm1 && (m->geom_contype[g2] & kPlatformOrBuilding) != 0) ||
         (arm2 && (m->geom_contype[g1] & kPlatformOrBuilding) != 0);
  }
  return n;
}

void CleverSim::SetArmGoal(const ArmVector& q_rad) {
  for (int i = 0; i < kArmDof; ++i) data_->ctrl[arm_act_[i]] = q_rad[i];
}

void CleverSim::SetWheelVelocities(double left_radps, double right_radps) {
  wheel_servo_ = false;
  data_->ctrl[wheel_left_act_] = left_radps;
  data_->ctrl[wheel_right_act_] = right_radps;
}

void CleverSim::SetWheelRateCommand(double left_radps, double right_radps) {
  wheel_servo_ = true;
  wheel_rate_cmd_radps_ = {left_radps, right_radps};
}

DistalMassTruth LoadBeyond(const DistalMassTruth& total, const DistalMassTruth& own) {
  DistalMassTruth load;
  const double m = total.mass_kg - own.mass_kg;
  if (!(m >= 1e-3)) return load;
  load.mass_kg = m;
  load.com_S_m = (total.mass_kg * total.com_S_m - own.mass_kg * own.com_S_m) / m;
  return load;
}

void CleverSim::SetCarriedLoad(const DistalMassTruth& load_S) {
  if (!(load_S.mass_kg >= 0) || !std::isfinite(load_S.mass_kg) || !load_S.com_S_m.allFinite()) {
    throw InputError("CleverSim::SetCarriedLoad: mass " + std::to_string(load_S.mass_kg) +
                     " kg: expected a finite mass >= 0 and a finite centre of gravity");
  }
  carried_load_S_ = load_S;
  if (!stepped_since_reset_) ForwardHeld();
}

void CleverSim::SetGripSlipping(bool slipping) {
  mjModel* m = model_.get();
  mjtNum* range = m->actuator_forcerange + 2 * gripper_act_;
  if (slipping == grip_slipping_) return;
  grip_slipping_ = slipping;
  if (slipping) {
    gripper_forcerange_N_[0] = range[0];
    gripper_forcerange_N_[1] = range[1];
    range[0] *= kSlipGripFraction;
    range[1] *= kSlipGripFraction;
    if (held_body_ >= 0) {
      for (const Hold& h : holds_) {
        for (const int e : h.eqs) m->eq_active[e] = 0;
      }
      OnHoldsChanged();
      if (stepped_since_reset_) mj_step1(m, data_.get());  // this instant's constraints without it
    }
  } else {
    range[0] = gripper_forcerange_N_[0];
    range[1] = gripper_forcerange_N_[1];
  }
}

void CleverSim::SetGripperOpening(double per_finger_m) {
  mjModel* m = model_.get();
  const double lo = m->jnt_range[2 * finger_left_jnt_], hi = m->jnt_range[2 * finger_left_jnt_ + 1];
  const double x =
      m->jnt_limited[finger_left_jnt_] ? std::clamp(per_finger_m, lo, hi) : per_finger_m;
  jaw_target_m_ = x;
  if (stepped_since_reset_) {
    const double opening =
        0.5 * (data_->qpos[finger_left_qpos_adr_] + data_->qpos[finger_right_qpos_adr_]);
    // Opening lets go: every hold switches off, the object is left to friction and gravity.
    if (x > opening + kJawCommandMargin_m && held_body_ >= 0) {
      for (const Hold& h : holds_) {
        for (const int e : h.eqs) m->eq_active[e] = 0;
      }
      OnHoldsChanged();
      // The constraints of this instant were made with the hold (by the last step's mj_step1):
      // make them again without it, as a full mj_step of this state would.
      mj_step1(m, data_.get());
    }
    // A command to the other side of the jaws than the goal (open after pressing on an object,
    // close after opening) starts from where the jaws are.
    if ((x - opening) * (jaw_goal_m_ - opening) < 0.0) {
      jaw_goal_m_ = opening;
      jaw_goal_v_mps_ = 0.0;
    }
    if ((x - jaw_goal_m_) * jaw_goal_v_mps_ < 0.0) jaw_goal_v_mps_ = 0.0;
    return;
  }
  // Before the first step the fingers are put where the servo will hold them (within the joint
  // range; the right finger mirrors the left one through the coupling), so they do not start by
  // moving: a 5 mm opening move at start-up reads 0.85 N on the F/T sensor at t = 0 (measured,
  // factory_hall, 0.025 -> 0.03 m).
  jaw_goal_m_ = x;
  jaw_goal_v_mps_ = 0.0;
  data_->ctrl[gripper_act_] = x;
  data_->qpos[finger_left_qpos_adr_] = x;
  data_->qpos[finger_right_qpos_adr_] = x;
  ForwardHeld();
}

void CleverSim::SetTcpWrench_W(const Eigen::Vector3d& force_W_N,
                               const Eigen::Vector3d& moment_W_Nm) {
  tcp_force_W_ = force_W_N;
  tcp_moment_W_ = moment_W_Nm;
}

void CleverSim::ApplyForces() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  if (wheel_servo_) {
    const auto enc = WheelEncoders_rad();
    for (int i = 0; i < 2; ++i) {
      const std::size_t w = static_cast<std::size_t>(i);
      wheel_angle_ref_rad_[w] += wheel_rate_cmd_radps_[w] * m->opt.timestep;
      d->ctrl[i == 0 ? wheel_left_act_ : wheel_right_act_] =
          wheel_rate_cmd_radps_[w] + kWheelPositionGain_per_s * (wheel_angle_ref_rad_[w] - enc[w]);
    }
  }
  // The arm's servos hold position like geared modules with gravity compensation: feed forward the
  // bias forces (gravity, Coriolis) of the arm dofs at this instant (mj_step1's velocity stage),
  // and the damping force of the commanded joint velocity (velocity feed-forward).
  ArmVector feed_forward_Nm;
  for (int i = 0; i < kArmDof; ++i) {
    const int dof = arm_dof_adr_[i];
    feed_forward_Nm[i] = d->qfrc_bias[dof] + m->dof_damping[dof] * arm_qd_ref_[i];
  }
  if (carried_load_S_.mass_kg > 0) {
    // The carried load's weight, held up at its centre of gravity c: each arm joint (a hinge, an
    // ancestor of the gripper) gives tau = (axis x (c - anchor)) . (-m g).
    const Eigen::Vector3d c_W = X_WS() * carried_load_S_.com_S_m;
    const Eigen::Vector3d support_W =
        -carried_load_S_.mass_kg *
        Eigen::Vector3d(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
    for (int i = 0; i < kArmDof; ++i) {
      const int j = arm_jnt_[i];
      const Eigen::Vector3d axis(d->xaxis + 3 * j);
      const Eigen::Vector3d anchor(d->xanchor + 3 * j);
      feed_forward_Nm[i] += axis.cross(c_W - anchor).dot(support_W);
    }
  }
  ClampArmTorques(feed_forward_Nm);
  // The pan/tilt unit holds its cameras like the arm's modules: its servos feed forward the bias
  // forces of their dofs (the tilt stage's weight about the tilt axis), so the head does not sag
  // below its goal (0.12 N m on the tilt at home, tests/sim/head_hold_test.cc; not clamped).
  for (const int dof : head_dof_adr_) d->qfrc_applied[dof] = d->qfrc_bias[dof];
  // xfrc_applied acts at the body's centre of mass: move the hand's moment from the TCP there.
  const Eigen::Vector3d p_tcp(d->site_xpos + 3 * tcp_site_);
  const Eigen::Vector3d p_com(d->xipos + 3 * gripper_body_);
  const Eigen::Vector3d moment_com = tcp_moment_W_ + (p_tcp - p_com).cross(tcp_force_W_);
  mjtNum* xf = d->xfrc_applied + 6 * gripper_body_;
  for (int i = 0; i < 3; ++i) {
    xf[i] = tcp_force_W_[i];
    xf[3 + i] = moment_com[i];
  }
}

void CleverSim::ClampArmTorques(const ArmVector& feed_forward_Nm) {
  // MuJoCo clamps only the actuator's own force (to forcerange, the rated torque); qfrc_applied is
  // clamped by nothing. So the servo's force of the coming step is computed here as mj_step2 will
  // compute it (gain x clamped ctrl + bias at the current position and velocity, clamped to
  // forcerange; nothing moves between here and mj_step2's actuation stage), and the feed-forward
  // gets what the rating leaves: servo + qfrc_applied = clamp(servo + feed-forward).
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  for (int i = 0; i < kArmDof; ++i) {
    const int a = arm_act_[i];
    const int dof = arm_dof_adr_[i];
    double ctrl = d->ctrl[a];
    if (m->actuator_ctrllimited[a]) {
      ctrl = std::clamp(ctrl, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
    }
    const mjtNum* gain = m->actuator_gainprm + mjNGAIN * a;
    const mjtNum* bias = m->actuator_biasprm + mjNBIAS * a;
    const double limit = arm_torque_limit_Nm_[i];
    const double servo = std::clamp(
        gain[0] * ctrl + bias[0] + bias[1] * d->qpos[arm_qpos_adr_[i]] + bias[2] * d->qvel[dof],
        -limit, limit);
    // The servo's derivative term acts through the joint damping (implicit in the integrator);
    // the motor supplies it, so it counts against the rating. Evaluated at this state's velocity.
    const double derivative = -arm_servo_damping_[i] * d->qvel[dof];
    const double demand = servo + feed_forward_Nm[i] + derivative;
    const double total = std::clamp(demand, -limit, limit);
    d->qfrc_applied[dof] = total - servo - derivative;
    arm_torque_demand_Nm_[i] = demand;
    arm_torque_Nm_[i] = total;
  }
}

void CleverSim::Step() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  MoveJawGoal();
  ApplyForces();
  stepped_since_reset_ = true;
  // The data is as mj_step1 (or Reset's mj_forward) left it: positions, velocities, collisions,
  // position- and velocity-stage sensors of this instant. mj_step2 adds the forces just applied,
  // the accelerations, constraint forces and acceleration-stage sensors (F/T, finger pads), and
  // integrates; mj_step1 then computes the new instant, which the next Step's mj_step2 goes on
  // from. Together the same physics as mj_step, with every pose of the new instant and no extra
  // kinematics pass. The acceleration-stage readings stay those of the step: one tick (1 ms) old,
  // as a sampled sensor's reading is.
  mj_step2(m, d);
  // A hold switches on from the step's contacts and their forces (mj_step1 replaces both) ...
  const bool engage = FindHoldsToEngage();
  mj_step1(m, d);
  distal_contacts_ = -1;
  if (engage) {
    // ... anchored at the new instant's poses; the new instant's constraints are then made again
    // with it, as a full mj_step of that state would make them.
    EngageHolds();
    mj_step1(m, d);
  }
}

}  // namespace clever::sim
