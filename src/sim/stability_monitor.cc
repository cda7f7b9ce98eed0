#include "clever/sim/stability_monitor.h"

#include <Eigen/Core>
#include <cmath>
#include <sstream>

namespace clever::sim {

namespace {
const char* WarningName(int i) {
  switch (i) {
    case mjWARN_INERTIA:
      return "(near) singular inertia matrix";
    case mjWARN_CONTACTFULL:
      return "too many contacts in the contact list";
    case mjWARN_CNSTRFULL:
      return "too many constraints";
    case mjWARN_VGEOMFULL:
      return "too many visual geoms";
    case mjWARN_BADQPOS:
      return "bad number in qpos";
    case mjWARN_BADQVEL:
      return "bad number in qvel";
    case mjWARN_BADQACC:
      return "bad number in qacc";
    case mjWARN_BADCTRL:
      return "bad number in ctrl";
    default:
      return "unknown warning";
  }
}

bool AllFinite(const mjtNum* v, int n) {
  return Eigen::Map<const Eigen::Matrix<mjtNum, Eigen::Dynamic, 1>>(v, n).allFinite();
}

int FirstNonFinite(const mjtNum* v, int n) {
  int i = 0;
  while (i < n && std::isfinite(v[i])) ++i;
  return i;
}
}  // namespace

StabilityMonitor::StabilityMonitor(const mjModel* m, StabilityParams params)
    : m_(m), params_(params), scratch_(static_cast<std::size_t>(m->nv)) {}

void StabilityMonitor::Fail(std::string cause) {
  status_.ok = false;
  status_.cause = std::move(cause);
}

const StabilityStatus& StabilityMonitor::Check(const mjData* d, double t_s) {
  if (!status_.ok) return status_;
  status_.time_s = t_s;  // kept with the first failure
  ++steps_;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number != warning_counts_[i]) {
      warning_counts_[i] = d->warning[i].number;
      if (i == mjWARN_VGEOMFULL) continue;  // a rendering matter, not physics
      std::ostringstream s;
      s << "MuJoCo warning: " << WarningName(i) << " (info " << d->warning[i].lastinfo << ")";
      Fail(s.str());
      return status_;
    }
  }
  // One vectorised pass over each vector; the element is looked for only when one is bad.
  if (!AllFinite(d->qpos, m_->nq)) {
    Fail("NaN/Inf in qpos[" + std::to_string(FirstNonFinite(d->qpos, m_->nq)) + "]");
    return status_;
  }
  if (!AllFinite(d->qvel, m_->nv)) {
    Fail("NaN/Inf in qvel[" + std::to_string(FirstNonFinite(d->qvel, m_->nv)) + "]");
    return status_;
  }
  for (int c = 0; c < d->ncon; ++c) {
    if (d->contact[c].dist < -params_.max_penetration_m) {
      std::ostringstream s;
      s << "exploding contact: penetration " << -d->contact[c].dist << " m between geoms "
        << (mj_id2name(m_, mjOBJ_GEOM, d->contact[c].geom1)
                ? mj_id2name(m_, mjOBJ_GEOM, d->contact[c].geom1)
                : "?")
        << " and "
        << (mj_id2name(m_, mjOBJ_GEOM, d->contact[c].geom2)
                ? mj_id2name(m_, mjOBJ_GEOM, d->contact[c].geom2)
                : "?")
        << " exceeds " << params_.max_penetration_m << " m";
      Fail(s.str());
      return status_;
    }
  }
  if (params_.energy_check_every_steps > 0 && steps_ % params_.energy_check_every_steps == 0) {
    mj_mulM(m_, d, scratch_.data(), d->qvel);
    double ke = 0;
    for (int i = 0; i < m_->nv; ++i) ke += 0.5 * d->qvel[i] * scratch_[i];
    if (!(ke <= params_.max_kinetic_energy_J)) {
      std::ostringstream s;
      s << "energy blow-up: kinetic energy " << ke << " J exceeds " << params_.max_kinetic_energy_J
        << " J";
      Fail(s.str());
    }
  }
  return status_;
}

}  // namespace clever::sim
