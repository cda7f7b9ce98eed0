#include "clever/perception/synthetic_shapes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "clever/core/error.h"

namespace clever::perception {
namespace {

double WallArea(const CupShape& c) { return 2.0 * kPi * c.radius_m * c.height_m; }
double HandleArea(const CupShape& c) {
  return 2.0 * kPi * kPi * c.handle_radius_m * c.handle_thickness_m;  // half a torus
}

// Index of the part to sample from, by area.
std::size_t PickByArea(const double* areas, std::size_t count, Rng& rng) {
  double total = 0.0;
  for (std::size_t i = 0; i < count; ++i) total += areas[i];
  double u = rng.Uniform(0.0, total);
  for (std::size_t i = 0; i + 1 < count; ++i) {
    if (u < areas[i]) return i;
    u -= areas[i];
  }
  return count - 1;
}

}  // namespace

double SurfaceArea(const CupShape& cup) { return WallArea(cup) + HandleArea(cup); }

double SurfaceArea(const BoxShape& box) {
  const Eigen::Vector3d& s = box.size_m;
  return s.x() * s.y() + 2.0 * s.z() * (s.x() + s.y());
}

PointCloud SampleSurface(const CupShape& cup, std::size_t n, Rng& rng) {
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3d> nrm;
  p.reserve(n);
  nrm.reserve(n);
  const double areas[2] = {WallArea(cup), HandleArea(cup)};
  const double R = cup.handle_radius_m;
  const double rho = cup.handle_thickness_m;
  while (p.size() < n) {
    if (PickByArea(areas, 2, rng) == 0) {
      const double theta = rng.Uniform(-kPi, kPi);
      const Eigen::Vector3d radial(std::cos(theta), std::sin(theta), 0.0);
      p.push_back(cup.radius_m * radial + Eigen::Vector3d(0, 0, rng.Uniform(0.0, cup.height_m)));
      nrm.push_back(radial);
    } else {
      // Torus: area element proportional to (R + rho cos phi); rejection keeps it uniform.
      const double theta = rng.Uniform(-kPi / 2.0, kPi / 2.0);
      const double phi = rng.Uniform(-kPi, kPi);
      if (rng.Uniform(0.0, R + rho) > R + rho * std::cos(phi)) continue;
      const Eigen::Vector3d e1(std::cos(theta), 0.0, std::sin(theta));
      const Eigen::Vector3d e2(0.0, 1.0, 0.0);
      const Eigen::Vector3d centre(cup.radius_m, 0.0, cup.height_m / 2.0);
      const Eigen::Vector3d normal = std::cos(phi) * e1 + std::sin(phi) * e2;
      const Eigen::Vector3d point = centre + R * e1 + rho * normal;
      if (point.head<2>().norm() < cup.radius_m) continue;  // inside the wall: not surface
      p.push_back(point);
      nrm.push_back(normal);
    }
  }
  return PointCloud("O", std::move(p), std::move(nrm));
}

PointCloud SampleSurface(const BoxShape& box, std::size_t n, Rng& rng) {
  const Eigen::Vector3d h = box.size_m / 2.0;
  const Eigen::Vector3d& s = box.size_m;
  // top, +x, -x, +y, -y
  const double areas[5] = {s.x() * s.y(), s.y() * s.z(), s.y() * s.z(), s.x() * s.z(),
                           s.x() * s.z()};
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3d> nrm;
  p.reserve(n);
  nrm.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t face = PickByArea(areas, 5, rng);
    const double u = rng.Uniform(-1.0, 1.0);
    const double v = rng.Uniform(-1.0, 1.0);
    switch (face) {
      case 0:
        p.emplace_back(u * h.x(), v * h.y(), s.z());
        nrm.emplace_back(0.0, 0.0, 1.0);
        break;
      case 1:
      case 2: {
        const double sign = face == 1 ? 1.0 : -1.0;
        p.emplace_back(sign * h.x(), u * h.y(), (v + 1.0) * h.z());
        nrm.emplace_back(sign, 0.0, 0.0);
        break;
      }
      default: {
        const double sign = face == 3 ? 1.0 : -1.0;
        p.emplace_back(u * h.x(), sign * h.y(), (v + 1.0) * h.z());
        nrm.emplace_back(0.0, sign, 0.0);
        break;
      }
    }
  }
  return PointCloud("O", std::move(p), std::move(nrm));
}

PointCloud SampleRectangle(double size_x_m, double size_y_m, std::size_t n, Rng& rng,
                           const std::string& frame) {
  std::vector<Eigen::Vector3d> p;
  p.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.emplace_back(rng.Uniform(-size_x_m / 2.0, size_x_m / 2.0),
                   rng.Uniform(-size_y_m / 2.0, size_y_m / 2.0), 0.0);
  }
  std::vector<Eigen::Vector3d> nrm(n, Eigen::Vector3d::UnitZ());
  return PointCloud(frame, std::move(p), std::move(nrm));
}

PointCloud ScanView(const PointCloud& surface, const Eigen::Vector3d& p_scanner,
                    double range_sigma_m, Rng& rng) {
  if (!surface.has_normals()) throw InputError("ScanView: the surface cloud has no normals");
  std::vector<Eigen::Vector3d> out;
  out.reserve(surface.size());
  for (std::size_t i = 0; i < surface.size(); ++i) {
    const Eigen::Vector3d ray = surface.points()[i] - p_scanner;
    if (surface.normals()[i].dot(ray) >= 0.0) continue;  // facing away
    const double range = ray.norm();
    // Box-Muller's numbers, as the perception tests and figures were made with
    // (Rng::NormalBoxMuller).
    out.push_back(p_scanner + (range + rng.NormalBoxMuller(0.0, range_sigma_m)) * (ray / range));
  }
  return PointCloud(surface.frame(), std::move(out));
}

TableScene MakeTableScene(const TableSceneParams& params, const CupShape& cup,
                          const std::vector<Pose2>& on_table, Rng& rng) {
  TableScene scene;
  scene.p_scanner_W = params.p_scanner_W;
  Transform X_WT;
  X_WT.p = Eigen::Vector3d(0.0, 0.0, params.table_height_m);
  const double table_area = params.table_size_x_m * params.table_size_y_m;
  PointCloud surfaces_W =
      SampleRectangle(params.table_size_x_m, params.table_size_y_m,
                      static_cast<std::size_t>(table_area * params.density_per_m2), rng, "T")
          .Transformed(X_WT, "W");
  const auto n_cup = static_cast<std::size_t>(SurfaceArea(cup) * params.density_per_m2);
  for (const Pose2& pose : on_table) {
    Transform X_WO = X_WT * PlatformTransform(pose);
    scene.X_WO.push_back(X_WO);
    surfaces_W.Append(SampleSurface(cup, n_cup, rng).Transformed(X_WO, "W"));
  }
  scene.scene_W = ScanView(surfaces_W, params.p_scanner_W, params.range_sigma_m, rng);
  return scene;
}

PointCloud ScanModel(const CupShape& cup, const Transform& X_WO, const Eigen::Vector3d& p_scanner_W,
                     double range_sigma_m, double min_height_m, std::size_t n, Rng& rng) {
  // Oversample, view, cut, then keep n at random (partial Fisher-Yates).
  const PointCloud view_O = ScanView(SampleSurface(cup, 4 * n, rng).Transformed(X_WO, "W"),
                                     p_scanner_W, range_sigma_m, rng)
                                .Transformed(X_WO.inverse(), "O");
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < view_O.size(); ++i) {
    if (view_O.points()[i].z() >= min_height_m) idx.push_back(i);
  }
  if (idx.size() < n) {
    throw InputError("ScanModel: the cut view has " + std::to_string(idx.size()) +
                     " points, fewer than the " + std::to_string(n) + " asked for");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto j = i + static_cast<std::size_t>(rng.NextU64() % (idx.size() - i));
    std::swap(idx[i], idx[j]);
  }
  idx.resize(n);
  return view_O.Select(idx);
}

}  // namespace clever::perception
