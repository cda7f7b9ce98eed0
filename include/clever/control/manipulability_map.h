#pragma once
/// A map of the arm's manipulability over a horizontal grid in P, to choose the preferred point
/// `P r_pref` of section 4.3 (equation 9).
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <vector>

#include "clever/control/dls_ik.h"
#include "clever/control/serial_chain.h"

namespace clever::control {

class ManipulabilityMap {
 public:
  struct Params {
    double x_min_m = 0.0;
    double x_max_m = 1.0;
    double y_min_m = -0.8;
    double y_max_m = 0.8;
    double step_m = 0.05;
    double z_m = 0.8;                                        ///< tool height in P.
    Eigen::Matrix3d A_tool_P = Eigen::Matrix3d::Identity();  ///< fixed tool orientation in P.
    /// IK used per cell. Its task weights also pick the manipulability rows (weight > 0). A large
    /// per-call step suits an offline map; each cell gets up to `ik_calls_per_cell` calls.
    DlsIk::Params ik = [] {
      DlsIk::Params p;
      p.max_joint_step_rad = kPi;
      return p;
    }();
    int ik_calls_per_cell = 10;
    /// Throws InputError naming the field and its bound.
    void Validate() const;
  };

  struct Cell {
    double x_m = 0.0;
    double y_m = 0.0;
    bool reachable = false;
    double manipulability = 0.0;  ///< sqrt(det(J Jᵀ)) over the task rows; 0 where unreachable.
    Eigen::VectorXd q;            ///< the IK solution (empty where unreachable).
  };

  struct Map {
    int nx = 0;
    int ny = 0;
    std::vector<Cell> cells;  ///< index ix + nx * iy; x_m = x_min + ix step, y_m = y_min + iy step.
    const Cell& at(int ix, int iy) const { return cells[static_cast<std::size_t>(ix + nx * iy)]; }
  };

  /// Validates `params` against `chain` (throws InputError).
  ManipulabilityMap(const SerialChain& chain, const Params& params);

  /// Solves IK for every cell (serpentine order, warm-started from the previous reachable
  /// neighbour, falling back to `q_seed`) and records the manipulability. Throws
  /// std::invalid_argument when q_seed has the wrong size.
  Map Compute(const Eigen::VectorXd& q_seed) const;

  /// The reachable cell of highest manipulability with x_m >= `x_min_m` (keep r_pref_x away from
  /// the wheel axis, det Φ = r_pref_x); ties go to the first in index order. Empty when none
  /// qualifies.
  static std::optional<Cell> ProposePreferredPoint(
      const Map& map, double x_min_m = -std::numeric_limits<double>::infinity());

  const Params& params() const { return params_; }

 private:
  SerialChain chain_;
  Params params_;
  DlsIk ik_;
};

}  // namespace clever::control
