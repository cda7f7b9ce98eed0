#include "clever/perception/above_model.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "clever/core/error.h"
#include "clever/perception/kd_tree.h"

namespace clever::perception {

void AboveModelParams::Validate() const {
  if (!(std::isfinite(column_radius_m) && column_radius_m > 0.0 && column_radius_m <= 1.0))
    throw InputError("above model: column_radius_m = " + std::to_string(column_radius_m) +
                     " (expected > 0 and <= 1)");
  if (!(std::isfinite(margin_m) && margin_m >= 0.0 && margin_m <= 1.0))
    throw InputError("above model: margin_m = " + std::to_string(margin_m) + " (expected 0 to 1)");
}

AboveModelScore ScoreAboveModel(const PointCloud& model_O, const Transform& X_SO,
                                const PointCloud& scene_S, const AboveModelParams& params) {
  params.Validate();
  AboveModelScore score;
  if (model_O.empty() || scene_S.empty()) return score;
  // The model's footprint: its points placed in S and flattened onto z = 0.
  std::vector<Eigen::Vector3d> flat;
  flat.reserve(model_O.size());
  double top_m = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p_O : model_O.points()) {
    const Eigen::Vector3d p_S = X_SO * p_O;
    top_m = std::max(top_m, p_S.z());
    flat.emplace_back(p_S.x(), p_S.y(), 0.0);
  }
  const PointCloud footprint(scene_S.frame(), std::move(flat));
  const KdTree tree(footprint);
  const auto r2 = static_cast<float>(params.column_radius_m * params.column_radius_m);
  for (const Eigen::Vector3d& q : scene_S.points()) {
    std::uint32_t index = 0;
    float d2 = 0.0f;
    const Eigen::Vector3f q_flat(static_cast<float>(q.x()), static_cast<float>(q.y()), 0.0f);
    if (!tree.NearestWithin(q_flat, r2, &index, &d2)) continue;
    ++score.over;
    if (q.z() > top_m + params.margin_m) ++score.above;
  }
  return score;
}

}  // namespace clever::perception
