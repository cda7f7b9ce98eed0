#include "clever/sim/arm_chain.h"

#include <vector>

namespace clever::sim {

control::SerialChain BuildArmChain(const CleverSim& sim) {
  const mjModel* m = sim.model();
  DataPtr d(mj_makeData(m));
  // Platform at the origin, arm at zero: world coordinates are P coordinates.
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
  const int base_joint = m->body_jntadr[sim.base_body()];
  const int a = m->jnt_qposadr[base_joint];
  for (int k = 0; k < 7; ++k) d->qpos[a + k] = (k == 3) ? 1.0 : 0.0;
  for (int i = 0; i < kArmDof; ++i) d->qpos[sim.ArmQposAdr(i)] = 0.0;
  mj_kinematics(m, d.get());

  std::vector<control::RevoluteJoint> joints;
  Transform X_P_prev;  // identity: the chain starts in P
  const auto& geo = sim.geometry();
  for (int i = 0; i < kArmDof; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, ("arm_j" + std::to_string(i + 1)).c_str());
    const int body = m->jnt_bodyid[j];
    // The joint frame: the body's orientation, at the joint's anchor.
    Transform X_P_joint = TransformFromMj(d->xpos + 3 * body, d->xmat + 9 * body);
    X_P_joint.p = Eigen::Vector3d(d->xanchor + 3 * j);
    const Eigen::Vector3d axis_P(d->xaxis + 3 * j);
    control::RevoluteJoint rj;
    rj.X_parent_joint = X_P_prev.inverse() * X_P_joint;
    rj.axis_J = (X_P_joint.R.transpose() * axis_P).normalized();
    rj.q_min_rad = geo.q_min_rad[i];
    rj.q_max_rad = geo.q_max_rad[i];
    joints.push_back(rj);
    X_P_prev = X_P_joint;
  }
  const int tcp = sim.tcp_site();
  const Transform X_P_tcp = TransformFromMj(d->site_xpos + 3 * tcp, d->site_xmat + 9 * tcp);
  return control::SerialChain(joints, X_P_prev.inverse() * X_P_tcp);
}

}  // namespace clever::sim
