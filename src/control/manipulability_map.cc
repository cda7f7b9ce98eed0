#include "clever/control/manipulability_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "clever/core/error.h"
#include "clever/core/rng.h"

namespace clever::control {
namespace {

std::array<bool, 6> TaskRows(const DlsIk::Vector6d& weights) {
  std::array<bool, 6> rows{};
  for (int i = 0; i < 6; ++i) rows[static_cast<std::size_t>(i)] = weights[i] > 0.0;
  return rows;
}

// A start's solution replaces the cell's only if it is this much nearer q_home: solutions on the
// same branch from different starts differ by the IK's posture tolerance, far less than this.
constexpr double kNearerBy_rad = 1e-4;

// A call that leaves the task error above this fraction of its value before the call has stalled
// (a local minimum or a joint limit): further calls from there are not tried.
constexpr double kStallRatio = 0.99;

// The 8 neighbours of a cell, in a fixed order.
constexpr int kNeighbours[8][2] = {{-1, 0},  {1, 0},  {0, -1}, {0, 1},
                                   {-1, -1}, {1, -1}, {-1, 1}, {1, 1}};

using Cell = ManipulabilityMap::Cell;
using Map = ManipulabilityMap::Map;

// An empty grid over the params' x-y range.
Map EmptyGrid(const ManipulabilityMap::Params& params) {
  Map map;
  // + 1e-9: a range that is a whole number of steps includes its end despite rounding.
  map.nx =
      static_cast<int>(std::floor((params.x_max_m - params.x_min_m) / params.step_m + 1e-9)) + 1;
  map.ny =
      static_cast<int>(std::floor((params.y_max_m - params.y_min_m) / params.step_m + 1e-9)) + 1;
  map.step_m = params.step_m;
  map.cells.resize(static_cast<std::size_t>(map.nx * map.ny));
  return map;
}

// Starts besides the neighbours and home: home with the first joint turned (a local solver can
// stall on a joint limit, e.g. the base joint asked to turn the long way round), the mirrored
// home (all joints negated: the other elbow/wrist branch) turned likewise, then the random
// restarts.
std::vector<Eigen::VectorXd> TurnedStarts(const SerialChain& chain, const Eigen::VectorXd& home) {
  std::vector<Eigen::VectorXd> turned_starts;
  constexpr double kTurns[] = {0.0, 0.5 * kPi, -0.5 * kPi, kPi, -kPi};
  for (double mirror : {1.0, -1.0}) {
    for (double turn_rad : kTurns) {
      if (mirror > 0 && turn_rad == 0.0) continue;  // home itself is always tried first
      Eigen::VectorXd start = mirror * home;
      start[0] += turn_rad;
      turned_starts.push_back(chain.ClampToLimits(start));
    }
  }
  return turned_starts;
}

// Random restarts of cell i, drawn uniformly within the limits from a stream of its own: each
// cell of a region that only another branch reaches gets different starts, and one reached cell
// is enough for the repair sweeps to fill the rest.
Eigen::VectorXd RandomStart(const SerialChain& chain, Rng& rng) {
  Eigen::VectorXd q(chain.num_joints());
  for (int j = 0; j < chain.num_joints(); ++j) {
    const RevoluteJoint& joint = chain.joints()[static_cast<std::size_t>(j)];
    q[j] = rng.Uniform(joint.q_min_rad, joint.q_max_rad);
  }
  return q;
}

// Solves the cells of one map: the first sweep, then the repair sweeps.
class GridSolver {
 public:
  GridSolver(const SerialChain& chain, const ManipulabilityMap::Params& params, const DlsIk& ik,
             const Eigen::VectorXd& home, const std::array<bool, 6>& rows, Map& map)
      : chain_(chain), params_(params), ik_(ik), home_(home), rows_(rows), map_(map) {}

  // Sets each cell's coordinates and its target pose, and whether it lies beyond the reach bound
  // over the IK's position rows.
  void PlaceTargets(const std::array<bool, 6>& ik_rows) {
    targets_.resize(map_.cells.size());
    beyond_reach_.resize(map_.cells.size());
    for (int iy = 0; iy < map_.ny; ++iy) {
      for (int ix = 0; ix < map_.nx; ++ix) {
        const auto i = static_cast<std::size_t>(ix + map_.nx * iy);
        Cell& cell = map_.cells[i];
        cell.x_m = params_.x_min_m + ix * params_.step_m;
        cell.y_m = params_.y_min_m + iy * params_.step_m;
        targets_[i].R = params_.A_tool_P;
        targets_[i].p = Eigen::Vector3d(cell.x_m, cell.y_m, params_.z_m);
        const Eigen::Vector3d d = targets_[i].p - chain_.FirstJointOrigin();
        double masked_distance2 = 0.0;
        for (int k = 0; k < 3; ++k) {
          if (ik_rows[static_cast<std::size_t>(k)]) masked_distance2 += d[k] * d[k];
        }
        beyond_reach_[i] = std::sqrt(masked_distance2) > chain_.ReachBound_m();
      }
    }
  }

  // First sweep, serpentine so that neighbours follow each other.
  void FirstSweep() {
    const std::vector<Eigen::VectorXd> turned_starts = TurnedStarts(chain_, home_);
    for (int iy = 0; iy < map_.ny; ++iy) {
      for (int k = 0; k < map_.nx; ++k) {
        const int ix = (iy % 2 == 0) ? k : map_.nx - 1 - k;
        const auto i = static_cast<std::size_t>(ix + map_.nx * iy);
        if (beyond_reach_[i]) continue;
        TryStart(i, home_);
        for (const Eigen::VectorXd& start : NeighbourSolutions(ix, iy)) TryStart(i, start);
        if (map_.cells[i].reachable) continue;
        for (const Eigen::VectorXd& start : turned_starts) {
          if (TryStart(i, start)) break;
        }
        Rng rng(params_.restart_seed, "manipulability_map_cell_" + std::to_string(i));
        for (int r = 0; r < params_.random_restarts && !map_.cells[i].reachable; ++r) {
          TryStart(i, RandomStart(chain_, rng));
        }
      }
    }
  }

  // Repair sweeps: an unreachable cell next to a cell reached in the previous sweep (or earlier in
  // this one) is retried from its neighbours' solutions, so a hole left by a local minimum is
  // filled from whichever side was reached.
  void RepairSweeps() {
    std::vector<bool> reached(map_.cells.size());
    for (std::size_t i = 0; i < map_.cells.size(); ++i) reached[i] = map_.cells[i].reachable;
    for (int sweep = 0; sweep < params_.max_repair_sweeps; ++sweep) {
      std::vector<bool> reached_now(map_.cells.size(), false);
      bool any = false;
      for (int iy = 0; iy < map_.ny; ++iy) {
        for (int ix = 0; ix < map_.nx; ++ix) {
          const auto i = static_cast<std::size_t>(ix + map_.nx * iy);
          if (beyond_reach_[i] || map_.cells[i].reachable) continue;
          bool next_to_new = false;
          for (const auto& o : kNeighbours) {
            const int jx = ix + o[0], jy = iy + o[1];
            if (jx < 0 || jy < 0 || jx >= map_.nx || jy >= map_.ny) continue;
            const auto j = static_cast<std::size_t>(jx + map_.nx * jy);
            next_to_new = next_to_new || reached[j] || reached_now[j];
          }
          if (!next_to_new) continue;
          for (const Eigen::VectorXd& start : NeighbourSolutions(ix, iy)) {
            if (TryStart(i, start)) reached_now[i] = any = true;
          }
        }
      }
      reached = reached_now;
      if (!any) break;
    }
  }

 private:
  // Up to ik_calls_per_cell IK calls from `q`, each from the last one's solution, until the IK
  // converges, reports the target out of reach, or stalls.
  [[nodiscard]] DlsIk::Result Solve(const Transform& target, Eigen::VectorXd q) const {
    DlsIk::Result result;
    double previous_error = std::numeric_limits<double>::infinity();
    for (int c = 0; c < params_.ik_calls_per_cell; ++c) {
      result = ik_.Solve(target, q);
      q = result.q;
      if (result.converged || (result.clamped_to_reach && !result.step_limited)) break;
      const double error = result.position_error_m + result.orientation_error_rad;
      if (!result.step_limited && error > kStallRatio * previous_error) break;
      previous_error = error;
    }
    return result;
  }

  // Solves cell i from `start`; keeps the solution if it reaches the cell and is nearer home than
  // the cell's current one. Returns whether the cell changed.
  bool TryStart(std::size_t i, const Eigen::VectorXd& start) {
    const DlsIk::Result result = Solve(targets_[i], start);
    if (!result.converged) return false;
    Cell& cell = map_.cells[i];
    if (cell.reachable && (result.q - home_).norm() >= (cell.q - home_).norm() - kNearerBy_rad) {
      return false;
    }
    cell.reachable = true;
    cell.q = result.q;
    cell.manipulability = chain_.Manipulability(result.q, rows_);
    return true;
  }

  // Copies, not references: TryStart may replace a neighbour's q while it is in use.
  [[nodiscard]] std::vector<Eigen::VectorXd> NeighbourSolutions(int ix, int iy) const {
    std::vector<Eigen::VectorXd> starts;
    for (const auto& o : kNeighbours) {
      const int jx = ix + o[0], jy = iy + o[1];
      if (jx < 0 || jy < 0 || jx >= map_.nx || jy >= map_.ny) continue;
      const Cell& neighbour = map_.at(jx, jy);
      if (neighbour.reachable) starts.push_back(neighbour.q);
    }
    return starts;
  }

  const SerialChain& chain_;
  const ManipulabilityMap::Params& params_;
  const DlsIk& ik_;
  const Eigen::VectorXd& home_;
  const std::array<bool, 6> rows_;
  Map& map_;
  std::vector<Transform> targets_;
  std::vector<bool> beyond_reach_;
};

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
  if (manipulability_rows) {
    bool any = false;
    for (bool row : *manipulability_rows) any = any || row;
    if (!any) throw InputError("ManipulabilityMap.manipulability_rows must select a row");
  }
  if (ik_calls_per_cell < 1) {
    throw InputError("ManipulabilityMap.ik_calls_per_cell must be >= 1, got " +
                     std::to_string(ik_calls_per_cell));
  }
  if (random_restarts < 0) {
    throw InputError("ManipulabilityMap.random_restarts must be >= 0, got " +
                     std::to_string(random_restarts));
  }
  if (max_repair_sweeps < 0) {
    throw InputError("ManipulabilityMap.max_repair_sweeps must be >= 0, got " +
                     std::to_string(max_repair_sweeps));
  }
  ik.Validate();
}

void ManipulabilityMap::ProposalParams::Validate() const {
  if (std::isnan(x_min_m)) throw InputError("ManipulabilityMap.x_min_m must not be NaN");
  if (!(std::isfinite(margin_radius_m) && margin_radius_m >= 0.0)) {
    throw InputError("ManipulabilityMap.margin_radius_m must be finite and >= 0, got " +
                     std::to_string(margin_radius_m));
  }
}

ManipulabilityMap::ManipulabilityMap(const SerialChain& chain, const Params& params)
    : chain_(chain), params_((params.Validate(), params)), ik_(chain, params.ik) {}

ManipulabilityMap::Map ManipulabilityMap::Compute(const Eigen::VectorXd& q_home) const {
  if (q_home.size() != chain_.num_joints()) {
    throw std::invalid_argument("ManipulabilityMap: q_home has " + std::to_string(q_home.size()) +
                                " entries, the chain has " + std::to_string(chain_.num_joints()) +
                                " joints");
  }
  Map map = EmptyGrid(params_);
  const std::array<bool, 6> ik_rows = TaskRows(params_.ik.task_weights);
  const std::array<bool, 6> rows = params_.manipulability_rows.value_or(ik_rows);
  const Eigen::VectorXd home = chain_.ClampToLimits(q_home);
  GridSolver solver(chain_, params_, ik_, home, rows, map);
  solver.PlaceTargets(ik_rows);
  solver.FirstSweep();
  solver.RepairSweeps();
  return map;
}

std::optional<ManipulabilityMap::Proposal> ManipulabilityMap::ProposePreferredPoint(
    const Map& map, const ProposalParams& params) {
  params.Validate();
  if (map.nx <= 0 || map.ny <= 0 || map.cells.size() != static_cast<std::size_t>(map.nx * map.ny)) {
    throw std::invalid_argument(
        "ManipulabilityMap: the map has " + std::to_string(map.cells.size()) +
        " cells, not nx * ny = " + std::to_string(map.nx) + " * " + std::to_string(map.ny));
  }
  // The neighbourhood: offsets within margin_radius_m (+ 1e-9: a radius of whole steps includes
  // the cells at that distance despite rounding).
  const int reach = map.step_m > 0.0
                        ? static_cast<int>(std::floor(params.margin_radius_m / map.step_m + 1e-9))
                        : 0;
  std::vector<std::array<int, 2>> offsets;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      if (std::hypot(dx, dy) * map.step_m <= params.margin_radius_m + 1e-9)
        offsets.push_back({dx, dy});
    }
  }
  std::vector<Proposal> candidates;
  for (int iy = 0; iy < map.ny; ++iy) {
    for (int ix = 0; ix < map.nx; ++ix) {
      const Cell& cell = map.at(ix, iy);
      if (!cell.reachable || cell.x_m < params.x_min_m) continue;
      if (params.on_axis_only && std::abs(cell.y_m) > 0.5 * map.step_m) continue;
      double worst = std::numeric_limits<double>::infinity();
      for (const auto& o : offsets) {
        const int jx = ix + o[0], jy = iy + o[1];
        if (jx < 0 || jy < 0 || jx >= map.nx || jy >= map.ny || !map.at(jx, jy).reachable) {
          worst = -1.0;  // off the grid or unreachable: no margin
          break;
        }
        worst = std::min(worst, map.at(jx, jy).manipulability);
      }
      if (worst >= 0.0) candidates.push_back(Proposal{cell, ix, iy, worst});
    }
  }
  // Equal within a relative 1e-9: rounding (mirror images, grid coordinates) decides nothing.
  auto equal = [](double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
  };
  double top = -1.0;
  for (const Proposal& c : candidates) top = std::max(top, c.margin_manipulability);
  std::optional<Proposal> best;
  for (const Proposal& c : candidates) {
    if (!equal(c.margin_manipulability, top)) continue;
    if (!best) {
      best = c;
      continue;
    }
    const double y = std::abs(c.cell.y_m), y_best = std::abs(best->cell.y_m);
    if (equal(y, y_best) ? (!equal(c.cell.manipulability, best->cell.manipulability) &&
                            c.cell.manipulability > best->cell.manipulability)
                         : y < y_best) {
      best = c;
    }
  }
  return best;
}

}  // namespace clever::control
