#include "clever/control/manipulability_map.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "clever/core/error.h"

namespace clever::control {
namespace {

std::array<bool, 6> TaskRows(const DlsIk::Vector6d& weights) {
  std::array<bool, 6> rows{};
  for (int i = 0; i < 6; ++i) rows[static_cast<std::size_t>(i)] = weights[i] > 0.0;
  return rows;
}

}  // namespace

void ManipulabilityMap::Params::Validate() const {
  auto finite = [](const char* name, double v) {
    if (!std::isfinite(v))
      throw InputError(std::string("ManipulabilityMap.") + name + " must be finite");
  };
  finite("x_min_m", x_min_m);
  finite("x_max_m", x_max_m);
  finite("y_min_m", y_min_m);
  finite("y_max_m", y_max_m);
  finite("z_m", z_m);
  if (!(x_min_m <= x_max_m)) {
    throw InputError("ManipulabilityMap.x_min_m must be <= x_max_m, got " +
                     std::to_string(x_min_m) + " > " + std::to_string(x_max_m));
  }
  if (!(y_min_m <= y_max_m)) {
    throw InputError("ManipulabilityMap.y_min_m must be <= y_max_m, got " +
                     std::to_string(y_min_m) + " > " + std::to_string(y_max_m));
  }
  if (!(std::isfinite(step_m) && step_m > 0.0)) {
    throw InputError("ManipulabilityMap.step_m must be finite and > 0, got " +
                     std::to_string(step_m));
  }
  const double cells = ((x_max_m - x_min_m) / step_m + 1.0) * ((y_max_m - y_min_m) / step_m + 1.0);
  if (cells > 1e6) {
    throw InputError("ManipulabilityMap.step_m gives " + std::to_string(cells) +
                     " cells, more than 1e6");
  }
  if (!A_tool_P.allFinite() ||
      (A_tool_P.transpose() * A_tool_P - Eigen::Matrix3d::Identity()).norm() > 1e-9) {
    throw InputError("ManipulabilityMap.A_tool_P must be a rotation matrix");
  }
  if (ik_calls_per_cell < 1) {
    throw InputError("ManipulabilityMap.ik_calls_per_cell must be >= 1, got " +
                     std::to_string(ik_calls_per_cell));
  }
  ik.Validate();
}

ManipulabilityMap::ManipulabilityMap(const SerialChain& chain, const Params& params)
    : chain_(chain), params_((params.Validate(), params)), ik_(chain, params.ik) {}

ManipulabilityMap::Map ManipulabilityMap::Compute(const Eigen::VectorXd& q_seed) const {
  if (q_seed.size() != chain_.num_joints()) {
    throw std::invalid_argument("ManipulabilityMap: q_seed has " + std::to_string(q_seed.size()) +
                                " entries, the chain has " + std::to_string(chain_.num_joints()) +
                                " joints");
  }
  Map map;
  // + 1e-9: a range that is a whole number of steps includes its end despite rounding.
  map.nx =
      static_cast<int>(std::floor((params_.x_max_m - params_.x_min_m) / params_.step_m + 1e-9)) + 1;
  map.ny =
      static_cast<int>(std::floor((params_.y_max_m - params_.y_min_m) / params_.step_m + 1e-9)) + 1;
  map.cells.resize(static_cast<std::size_t>(map.nx * map.ny));
  const std::array<bool, 6> rows = TaskRows(params_.ik.task_weights);

  auto solve = [&](const Transform& target, Eigen::VectorXd q) {
    DlsIk::Result result;
    for (int c = 0; c < params_.ik_calls_per_cell; ++c) {
      result = ik_.Solve(target, q);
      q = result.q;
      if (result.converged || (result.clamped_to_reach && !result.step_limited)) break;
    }
    return result;
  };

  const Eigen::VectorXd seed = chain_.ClampToLimits(q_seed);
  Eigen::VectorXd warm = seed;
  bool warm_valid = true;
  for (int iy = 0; iy < map.ny; ++iy) {
    for (int k = 0; k < map.nx; ++k) {
      const int ix =
          (iy % 2 == 0) ? k : map.nx - 1 - k;  // serpentine: neighbours follow each other
      Cell& cell = map.cells[static_cast<std::size_t>(ix + map.nx * iy)];
      cell.x_m = params_.x_min_m + ix * params_.step_m;
      cell.y_m = params_.y_min_m + iy * params_.step_m;
      Transform target;
      target.R = params_.A_tool_P;
      target.p = Eigen::Vector3d(cell.x_m, cell.y_m, params_.z_m);
      // Warm start from the previous cell; else from the reachable cell below; else from the seed.
      Eigen::VectorXd start = seed;
      if (warm_valid) {
        start = warm;
      } else if (iy > 0 && map.at(ix, iy - 1).reachable) {
        start = map.at(ix, iy - 1).q;
      }
      DlsIk::Result result = solve(target, start);
      // A local solver can stall on a joint limit (e.g. the base joint asked to turn the long way
      // round): retry from the seed and from the seed with its first joint turned by multiples of
      // 90°. The mirrored seed (all joints negated) tries the other elbow/wrist branch. Cells
      // beyond the chain's reach bound are not retried.
      constexpr double kTurns[] = {0.0, 0.5 * kPi, -0.5 * kPi, kPi, -kPi};
      const Eigen::Vector3d d = target.p - chain_.FirstJointOrigin();
      double masked_distance2 = 0.0;
      for (int i = 0; i < 3; ++i) {
        if (rows[static_cast<std::size_t>(i)]) masked_distance2 += d[i] * d[i];
      }
      const bool beyond_reach = std::sqrt(masked_distance2) > chain_.ReachBound_m();
      for (double mirror : {1.0, -1.0}) {
        for (double turn_rad : kTurns) {
          if (result.converged || beyond_reach) break;
          Eigen::VectorXd retry = mirror * seed;
          retry[0] += turn_rad;
          result = solve(target, chain_.ClampToLimits(retry));
        }
      }
      cell.reachable = result.converged;
      if (cell.reachable) {
        cell.q = result.q;
        cell.manipulability = chain_.Manipulability(result.q, rows);
        warm = result.q;
      }
      warm_valid = cell.reachable;
    }
  }
  return map;
}

std::optional<ManipulabilityMap::Cell> ManipulabilityMap::ProposePreferredPoint(const Map& map,
                                                                                double x_min_m) {
  std::optional<Cell> best;
  for (const Cell& cell : map.cells) {
    if (!cell.reachable || cell.x_m < x_min_m) continue;
    if (!best || cell.manipulability > best->manipulability) best = cell;
  }
  return best;
}

}  // namespace clever::control
