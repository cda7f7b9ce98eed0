#include "clever/perception/icp.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "clever/core/error.h"
#include "clever/perception/pose_error.h"

namespace clever::perception {
namespace {

constexpr std::uint32_t kNoMatch = std::numeric_limits<std::uint32_t>::max();

void Require(bool ok, const char* field, double value, const char* expected) {
  if (ok) return;
  std::ostringstream msg;
  msg << "icp: " << field << " = " << value << " (expected " << expected << ")";
  throw InputError(msg.str());
}

// Spreads the low 21 bits of v so that two zero bits follow each.
std::uint64_t Spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

const char* ToString(IcpStatus status) {
  switch (status) {
    case IcpStatus::kConverged:
      return "converged";
    case IcpStatus::kMaxIterations:
      return "max_iterations";
    case IcpStatus::kTooFewCorrespondences:
      return "too_few_correspondences";
    case IcpStatus::kDegenerate:
      return "degenerate";
    case IcpStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

void IcpParams::Validate() const {
  Require(max_iterations >= 1, "max_iterations", max_iterations, ">= 1");
  Require(std::isfinite(max_correspondence_distance_m) && max_correspondence_distance_m > 0.0,
          "max_correspondence_distance_m", max_correspondence_distance_m, "> 0");
  Require(trim_fraction > 0.0 && trim_fraction <= 1.0, "trim_fraction", trim_fraction, "in (0, 1]");
  Require(min_correspondences >= 6, "min_correspondences", min_correspondences, ">= 6");
  Require(max_normal_angle_rad > 0.0 && max_normal_angle_rad <= kPi, "max_normal_angle_rad",
          max_normal_angle_rad, "in (0, pi]");
  Require(translation_tolerance_m >= 0.0, "translation_tolerance_m", translation_tolerance_m,
          ">= 0");
  Require(rotation_tolerance_rad >= 0.0, "rotation_tolerance_rad", rotation_tolerance_rad, ">= 0");
  Require(relative_mse_tolerance >= 0.0, "relative_mse_tolerance", relative_mse_tolerance, ">= 0");
  Require(std::isfinite(search_eps) && search_eps >= 0.0, "search_eps", search_eps, ">= 0");
  Require(coarse_iterations >= 0 && coarse_iterations < max_iterations, "coarse_iterations",
          coarse_iterations, ">= 0 and < max_iterations");
  Require(coarse_stride >= 1, "coarse_stride", coarse_stride, ">= 1");
  Require(upright || !keep_height, "keep_height", 1.0, "only with upright");
}

Icp::Icp(const IcpParams& params) : params_(params) { params_.Validate(); }

void Icp::LoadModel(const PointCloud& model) {
  const std::size_t n = model.size();
  Eigen::Vector3d lo = model.points()[0];
  Eigen::Vector3d hi = lo;
  for (const Eigen::Vector3d& m : model.points()) {
    lo = lo.cwiseMin(m);
    hi = hi.cwiseMax(m);
  }
  // 10 bits per axis over the bounding box: finer than any leaf of the scene's tree.
  const Eigen::Vector3d scale = (1023.0 / (hi - lo).cwiseMax(1e-9).array()).matrix();
  morton_keys_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d c = (model.points()[i] - lo).cwiseProduct(scale);
    const std::uint64_t code = Spread3(static_cast<std::uint64_t>(c.x())) |
                               Spread3(static_cast<std::uint64_t>(c.y())) << 1 |
                               Spread3(static_cast<std::uint64_t>(c.z())) << 2;
    morton_keys_[i] = code << 32 | i;
  }
  std::sort(morton_keys_.begin(), morton_keys_.end());
  model_index_.resize(n);
  model_f_.resize(n);
  model_normals_f_.resize(model.has_normals() ? n : 0);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::uint32_t>(morton_keys_[k] & 0xffffffffu);
    model_index_[k] = i;
    model_f_[k] = model.points()[i].cast<float>();
    if (model.has_normals()) model_normals_f_[k] = model.normals()[i].cast<float>();
  }
}

std::size_t Icp::FindMatches(const KdTree& scene, const Transform& X_SM, std::size_t stride) {
  const Eigen::Matrix3f R = X_SM.R.cast<float>();
  const Eigen::Vector3f p = X_SM.p.cast<float>();
  const auto max_d2 = static_cast<float>(params_.max_correspondence_distance_m *
                                         params_.max_correspondence_distance_m);
  const bool check_normals =
      !model_normals_f_.empty() && scene.has_normals() && params_.max_normal_angle_rad < kPi;
  const auto min_cos = static_cast<float>(std::cos(params_.max_normal_angle_rad));
  const auto eps = static_cast<float>(params_.search_eps);
  std::size_t found = 0;
  for (std::size_t k = 0; k < model_f_.size(); k += stride) {
    const Eigen::Vector3f q_S = R * model_f_[k] + p;
    float bound = max_d2;
    if (params_.bound_search_by_last_match && last_match_[k] != kNoMatch) {
      // Slightly above the distance to the last match so that point itself still qualifies.
      const float d2 = (scene.point(last_match_[k]) - q_S).squaredNorm();
      bound = std::min(max_d2, d2 * (1.0f + 1e-5f) + 1e-12f);
    }
    std::uint32_t j = 0;
    float d2 = 0.0f;
    const bool hit = bound < max_d2 && eps == 0.0f
                         ? scene.NearestWithinNear(q_S, bound, last_match_[k], &j, &d2)
                         : scene.NearestWithin(q_S, bound, &j, &d2, eps);
    if (hit) {
      last_match_[k] = j;
      if (check_normals && std::abs(scene.normal(j).dot(R * model_normals_f_[k])) < min_cos) {
        continue;
      }
      matches_[found++] = Match{d2, model_index_[k], j};
    } else {
      last_match_[k] = kNoMatch;
    }
  }
  return found;
}

bool Icp::SolvePointToPoint(const KdTree& scene, const PointCloud& model, std::size_t kept,
                            Transform* X_SM) const {
  const auto& m = model.points();
  if (params_.upright) {
    // The increment Rz(theta), t on the moved points q = X_SM m: 2D Procrustes in x-y, z from
    // the centroids.
    Eigen::Vector3d c_q = Eigen::Vector3d::Zero();
    Eigen::Vector3d c_s = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < kept; ++k) {
      c_q += *X_SM * m[matches_[k].model];
      c_s += scene.point(matches_[k].scene).cast<double>();
    }
    c_q /= static_cast<double>(kept);
    c_s /= static_cast<double>(kept);
    if (params_.keep_height) c_s.z() = c_q.z();
    double sxx_syy = 0.0;
    double sxy_syx = 0.0;
    for (std::size_t k = 0; k < kept; ++k) {
      const Eigen::Vector3d q = *X_SM * m[matches_[k].model] - c_q;
      const Eigen::Vector3d s = scene.point(matches_[k].scene).cast<double>() - c_s;
      sxx_syy += q.x() * s.x() + q.y() * s.y();
      sxy_syx += q.x() * s.y() - q.y() * s.x();
    }
    if (!(std::hypot(sxx_syy, sxy_syx) > 1e-12)) return false;
    const Eigen::Matrix3d dR =
        Eigen::AngleAxisd(std::atan2(sxy_syx, sxx_syy), Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    X_SM->R = dR * X_SM->R;
    X_SM->p = dR * (X_SM->p - c_q) + c_s;
    return X_SM->R.allFinite() && X_SM->p.allFinite();
  }
  Eigen::Vector3d c_M = Eigen::Vector3d::Zero();
  Eigen::Vector3d c_S = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < kept; ++k) {
    c_M += m[matches_[k].model];
    c_S += scene.point(matches_[k].scene).cast<double>();
  }
  c_M /= static_cast<double>(kept);
  c_S /= static_cast<double>(kept);
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < kept; ++k) {
    H += (m[matches_[k].model] - c_M) *
         (scene.point(matches_[k].scene).cast<double>() - c_S).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d& sigma = svd.singularValues();
  // Rank 2 (a planar patch) still fixes the rotation; rank 1 (a line) does not.
  if (!(sigma(1) > 1e-9 * sigma(0))) return false;
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  X_SM->R = svd.matrixV() * D * svd.matrixU().transpose();
  X_SM->p = c_S - X_SM->R * c_M;
  return X_SM->R.allFinite() && X_SM->p.allFinite();
}

bool Icp::SolvePointToPlane(const KdTree& scene, const PointCloud& model, std::size_t kept,
                            Transform* X_SM) const {
  // Linearised about the current transform and about the centroid c of the moved model points
  // (a rotation about S's origin, metres away, would be ill-conditioned and its linearisation
  // error |q| angle^2 / 2 large): q = X_SM m, residual n.(c + (q - c) + w x (q - c) + v - s).
  const auto& m = model.points();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < kept; ++k) c += *X_SM * m[matches_[k].model];
  c /= static_cast<double>(kept);
  Eigen::Matrix<double, 6, 6> AtA = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> Atb = Eigen::Matrix<double, 6, 1>::Zero();
  for (std::size_t k = 0; k < kept; ++k) {
    const Eigen::Vector3d q = *X_SM * m[matches_[k].model];
    const Eigen::Vector3d s = scene.point(matches_[k].scene).cast<double>();
    const Eigen::Vector3d n = scene.normal(matches_[k].scene).cast<double>();
    Eigen::Matrix<double, 6, 1> a;
    a << (q - c).cross(n), n;
    AtA.selfadjointView<Eigen::Lower>().rankUpdate(a);
    Atb += a * n.dot(s - q);
  }
  AtA = AtA.selfadjointView<Eigen::Lower>();
  Eigen::Matrix<double, 6, 1> delta = Eigen::Matrix<double, 6, 1>::Zero();
  if (params_.upright && params_.keep_height) {
    // Only w_z, v_x and v_y: rows and columns 2..4.
    const Eigen::Matrix3d A3 = AtA.block<3, 3>(2, 2);
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(A3);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12)) return false;
    delta.segment<3>(2) = ldlt.solve(Eigen::Vector3d(Atb.segment<3>(2)));
  } else if (params_.upright) {
    // Only w_z and v: rows and columns 2..5.
    const Eigen::Matrix4d A4 = AtA.bottomRightCorner<4, 4>();
    const Eigen::LDLT<Eigen::Matrix4d> ldlt(A4);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12)) return false;
    delta.tail<4>() = ldlt.solve(Eigen::Vector4d(Atb.tail<4>()));
  } else {
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(AtA);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12)) return false;
    delta = ldlt.solve(Atb);
  }
  const Eigen::Vector3d w = delta.head<3>();
  const double angle = w.norm();
  const Eigen::Matrix3d dR = angle > 0.0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix()
                                         : Eigen::Matrix3d::Identity();
  // q' = c + dR (q - c) + v.
  X_SM->R = dR * X_SM->R;
  X_SM->p = dR * (X_SM->p - c) + c + delta.tail<3>();
  // Keep R orthonormal against round-off over many steps.
  X_SM->R = Eigen::Quaterniond(X_SM->R).normalized().toRotationMatrix();
  return X_SM->R.allFinite() && X_SM->p.allFinite();
}

double Icp::SurfaceMse(const KdTree& scene, const PointCloud& model, const Transform& X_SM,
                       std::size_t kept) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < kept; ++i) {
    const Match& match = matches_[i];
    const Eigen::Vector3d q_S = X_SM * model.points()[match.model];
    const double r =
        scene.normal(match.scene).cast<double>().dot(q_S - scene.point(match.scene).cast<double>());
    sum += r * r;
  }
  return sum / static_cast<double>(kept);
}

IcpResult Icp::Align(const KdTree& scene, const PointCloud& model, const Transform& X_SM_init) {
  IcpResult result;
  result.X_SM = X_SM_init;
  if (model.empty() || model.size() >= kNoMatch ||
      (params_.metric == IcpMetric::kPointToPlane && !scene.has_normals())) {
    result.status = IcpStatus::kInvalidInput;
    return result;
  }
  const std::size_t n = model.size();
  LoadModel(model);
  matches_.resize(n);
  last_match_.assign(n, kNoMatch);
  const auto coarse_stride = static_cast<std::size_t>(params_.coarse_stride);
  const std::size_t n_coarse = (n + coarse_stride - 1) / coarse_stride;
  const auto keep = [&](std::size_t used) {
    return static_cast<std::size_t>(
        std::ceil(params_.trim_fraction * static_cast<double>(used) - 1e-9));
  };

  Transform X_SM = X_SM_init;
  Transform X_SM_prev = X_SM_init;
  double mse_prev = std::numeric_limits<double>::infinity();
  for (int k = 0; k < params_.max_iterations; ++k) {
    const bool coarse = k < params_.coarse_iterations;
    const std::size_t used = coarse ? n_coarse : n;
    const std::size_t found = FindMatches(scene, X_SM, coarse ? coarse_stride : 1);
    const std::size_t kept = std::min(found, keep(used));
    result.iterations = k + 1;
    result.X_SM = X_SM;
    result.correspondences = static_cast<int>(kept);
    result.inlier_fraction = static_cast<double>(kept) / static_cast<double>(used);
    if (kept < static_cast<std::size_t>(params_.min_correspondences)) {
      result.status = IcpStatus::kTooFewCorrespondences;
      result.mse_m2 = 0.0;
      return result;
    }
    if (kept < found) {
      std::nth_element(matches_.begin(), matches_.begin() + static_cast<std::ptrdiff_t>(kept - 1),
                       matches_.begin() + static_cast<std::ptrdiff_t>(found),
                       [](const Match& a, const Match& b) { return a.dist2_m2 < b.dist2_m2; });
    }
    double sum_d2 = 0.0;
    for (std::size_t i = 0; i < kept; ++i) sum_d2 += matches_[i].dist2_m2;
    const double mse = sum_d2 / static_cast<double>(kept);
    result.mse_m2 = mse;
    if (k > params_.coarse_iterations) {
      const PoseError step = ComputePoseError(X_SM, X_SM_prev);
      const bool still = step.translation_m < params_.translation_tolerance_m &&
                         step.rotation_rad < params_.rotation_tolerance_rad;
      const bool flat = std::abs(mse - mse_prev) <= params_.relative_mse_tolerance * mse_prev &&
                        params_.relative_mse_tolerance > 0.0;
      if (still || flat) {
        result.status = IcpStatus::kConverged;
        result.surface_mse_m2 = scene.has_normals() ? SurfaceMse(scene, model, X_SM, kept) : -1.0;
        return result;
      }
    }
    if (k + 1 == params_.max_iterations) {
      // The matches are still those of X_SM: the surface MSE of the result, once.
      result.surface_mse_m2 = scene.has_normals() ? SurfaceMse(scene, model, X_SM, kept) : -1.0;
      break;
    }
    X_SM_prev = X_SM;
    mse_prev = mse;
    const bool solved = params_.metric == IcpMetric::kPointToPoint
                            ? SolvePointToPoint(scene, model, kept, &X_SM)
                            : SolvePointToPlane(scene, model, kept, &X_SM);
    if (!solved) {
      result.status = IcpStatus::kDegenerate;
      return result;
    }
  }
  result.status = IcpStatus::kMaxIterations;
  return result;
}

}  // namespace clever::perception
