#include "clever/sim/laser_scanner.h"

#include <cmath>
#include <cstddef>

#include "clever/core/error.h"
#include "clever/core/rng.h"
#include "clever/sim/mujoco_handles.h"

namespace clever::sim {

LaserScanner::LaserScanner(const mjModel* m, const std::string& site,
                           const sensors::LaserRangeModel::Params& params, std::uint64_t seed,
                           const std::string& platform_body)
    : m_(m), model_(params, Rng(seed, "laser:" + site)) {
  if (m == nullptr) throw InputError("LaserScanner: no model given");
  site_ = RequireId(m, mjOBJ_SITE, site, "");
  platform_body_ = RequireId(m, mjOBJ_BODY, platform_body, "");
  const int n = params.RayCount();
  beam_dir_L_.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double a = params.RayAngle_rad(i);
    beam_dir_L_.push_back(params.plane == sensors::ScanPlane::kXY
                              ? Eigen::Vector3d(std::cos(a), std::sin(a), 0.0)
                              : Eigen::Vector3d(std::cos(a), 0.0, std::sin(a)));
  }
  geomgroup_.fill(1);
  geomgroup_[kRobotGeomGroup] = 0;
}

void LaserScanner::Scan(const mjData* d, ScanLine* out) {
  const std::size_t n = beam_dir_L_.size();
  out->t_s = d->time;
  out->X_WL = TransformFromMj(d->site_xpos + 3 * site_, d->site_xmat + 9 * site_);
  out->X_WP = TransformFromMj(d->xpos + 3 * platform_body_, d->xmat + 9 * platform_body_);
  out->angle_rad.resize(n);
  out->range_m.resize(n);
  out->status.resize(n);
  out->true_range_m.resize(n);
  out->geom_id.resize(n);
  out->points_W.clear();
  out->points_P.clear();
  out->point_beam.clear();

  const Transform X_PW = out->X_WP.inverse();
  const Eigen::Vector3d& p_WL = out->X_WL.p;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d dir_W = out->X_WL.R * beam_dir_L_[i];
    int geom = -1;
    // flg_static 1: static geoms (walls, tables) are seen; bodyexclude -1: no body excluded.
    const double true_range_m =
        mj_ray(m_, d, p_WL.data(), dir_W.data(), geomgroup_.data(), 1, -1, &geom);
    const sensors::RangeReading r = model_.Measure(true_range_m);
    out->angle_rad[i] = params().RayAngle_rad(static_cast<int>(i));
    out->range_m[i] = r.range_m;
    out->status[i] = r.status;
    out->true_range_m[i] = true_range_m;
    out->geom_id[i] = geom;
    if (r.status == sensors::RangeStatus::kValid) {
      const Eigen::Vector3d p_W = p_WL + r.range_m * dir_W;
      out->points_W.push_back(p_W);
      out->points_P.push_back(X_PW * p_W);
      out->point_beam.push_back(static_cast<int>(i));
    }
  }
}

std::vector<Eigen::Vector3d> PointsW(const std::vector<ScanLine>& lines) {
  std::size_t n = 0;
  for (const ScanLine& l : lines) n += l.points_W.size();
  std::vector<Eigen::Vector3d> points;
  points.reserve(n);
  for (const ScanLine& l : lines) points.insert(points.end(), l.points_W.begin(), l.points_W.end());
  return points;
}

}  // namespace clever::sim
