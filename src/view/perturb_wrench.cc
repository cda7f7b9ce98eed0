#include "clever/view/perturb_wrench.h"

#include <array>

namespace clever::view {

BodyWrench PerturbWrench(const mjModel* m, mjData* d, const mjvPerturb& perturb) {
  BodyWrench out;
  const int b = perturb.select;
  if (b <= 0 || b >= m->nbody || perturb.active == 0) return out;
  mjtNum* row = d->xfrc_applied + 6 * b;
  std::array<mjtNum, 6> saved{};
  for (int i = 0; i < 6; ++i) {
    saved[static_cast<std::size_t>(i)] = row[i];
    row[i] = 0;
  }
  mjv_applyPerturbForce(m, d, &perturb);
  out.body = b;
  out.force_W_N = Eigen::Vector3d(row[0], row[1], row[2]);
  out.torque_W_Nm = Eigen::Vector3d(row[3], row[4], row[5]);
  for (int i = 0; i < 6; ++i) row[i] = saved[static_cast<std::size_t>(i)];
  return out;
}

bool InSubtree(const mjModel* m, int body, int ancestor) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == ancestor) return true;
  }
  return body == ancestor;
}

Wrench AboutPoint(const mjData* d, const BodyWrench& w, const Eigen::Vector3d& p_W) {
  Wrench out;
  if (w.body < 0) return out;
  const Eigen::Vector3d c_W(d->xipos[3 * w.body], d->xipos[3 * w.body + 1],
                            d->xipos[3 * w.body + 2]);
  out.force_N = w.force_W_N;
  out.torque_Nm = w.torque_W_Nm + (c_W - p_W).cross(w.force_W_N);
  return out;
}

Wrench Limited(const Wrench& w, double max_force_N, double max_torque_Nm) {
  Wrench out = w;
  const double f = w.force_N.norm();
  if (f > max_force_N && f > 0) out.force_N *= max_force_N / f;
  const double t = w.torque_Nm.norm();
  if (t > max_torque_Nm && t > 0) out.torque_Nm *= max_torque_Nm / t;
  return out;
}

}  // namespace clever::view
