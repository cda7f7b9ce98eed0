#include "clever/calibration/calibration_poses.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>

#include "clever/calibration/payload_calibration.h"
#include "clever/calibration/payload_model.h"
#include "clever/calibration/payload_regressor.h"
#include "clever/core/error.h"

namespace clever::calibration {
namespace {

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", x);
  return buf;
}

// Gravity directions in S for one layout: `centre` copies of the home direction a, `antipode` of
// -a, and a ring of `ring` directions at polar angle `ring_rad` from a.
std::vector<Eigen::Vector3d> Layout(const Eigen::Vector3d& a, int centre, int antipode, int ring,
                                    double ring_rad) {
  const Eigen::Vector3d helper =
      std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = helper.cross(a).normalized();
  const Eigen::Vector3d e2 = a.cross(e1);
  std::vector<Eigen::Vector3d> d;
  d.reserve(static_cast<std::size_t>(std::max(0, centre + ring + antipode)));
  for (int i = 0; i < centre; ++i) d.push_back(a);
  for (int k = 0; k < ring; ++k) {
    const double azimuth_rad = 2.0 * kPi * k / ring;
    d.push_back(std::cos(ring_rad) * a +
                std::sin(ring_rad) * (std::cos(azimuth_rad) * e1 + std::sin(azimuth_rad) * e2));
  }
  for (int i = 0; i < antipode; ++i) d.push_back(-a);
  return d;
}

// R_WS = R_WS_home R_tilt with R_tilt the smallest rotation that turns the home gravity direction a
// into d (gravity in S is R_tilt^T a = d, and the tilt angle is the angle between a and d).
std::vector<Eigen::Matrix3d> ToOrientations(const Eigen::Matrix3d& R_WS_home,
                                            const Eigen::Vector3d& a,
                                            const std::vector<Eigen::Vector3d>& d) {
  std::vector<Eigen::Matrix3d> out;
  out.reserve(d.size());
  for (const auto& d_S : d) {
    const Eigen::Matrix3d R_tilt = Eigen::Quaterniond::FromTwoVectors(d_S, a).toRotationMatrix();
    out.push_back(R_WS_home * R_tilt);
  }
  return out;
}

}  // namespace

PoseSetCondition ConditionOfPoseSet(const std::vector<Eigen::Matrix3d>& R_WS_set) {
  const int n = static_cast<int>(R_WS_set.size());
  Eigen::MatrixXd A_force(3 * n, 4), A_torque(3 * n, 6);
  for (int i = 0; i < n; ++i) {
    A_force.middleRows<3>(3 * i) = ForceRegressor(R_WS_set[i]);
    A_torque.middleRows<3>(3 * i) = TorqueRegressor(R_WS_set[i]);
  }
  return {ConditionNumber(A_force), ConditionNumber(A_torque)};
}

std::vector<Eigen::Matrix3d> DefaultCalibrationOrientations(const Eigen::Matrix3d& R_WS_home,
                                                            double max_tilt_rad, int count) {
  if (count < kMinCalibrationPoses || count > kMaxCalibrationPoses) {
    throw InputError("calibration pose count must be in [" + std::to_string(kMinCalibrationPoses) +
                     ", " + std::to_string(kMaxCalibrationPoses) + "], got " +
                     std::to_string(count));
  }
  if (!(max_tilt_rad > 0.0 && max_tilt_rad <= kPi + 1e-12)) {
    throw InputError("max_tilt_rad must be in (0, pi], got " + Num(max_tilt_rad));
  }
  if (!R_WS_home.allFinite() ||
      (R_WS_home.transpose() * R_WS_home - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
      R_WS_home.determinant() < 0.0) {
    throw InputError("R_WS_home is not a rotation");
  }
  const Eigen::Vector3d a = GravityDirection_S(R_WS_home);
  const bool can_turn_over = max_tilt_rad >= kPi - 1e-9;

  // Grid over the ring angle; 0.5 deg steps are finer than any wrist sets its pose.
  const int steps = static_cast<int>(std::ceil(max_tilt_rad / (0.5 * kPi / 180.0)));
  std::vector<Eigen::Vector3d> best;
  double best_worst = 0.0;
  for (int centre = 0; centre <= 1; ++centre) {
    for (int antipode = 0; antipode <= (can_turn_over ? 1 : 0); ++antipode) {
      const int ring = count - centre - antipode;
      if (ring < 3) continue;
      for (int j = 1; j <= steps; ++j) {
        const double ring_rad = max_tilt_rad * j / steps;
        const std::vector<Eigen::Vector3d> d = Layout(a, centre, antipode, ring, ring_rad);
        const double worst = ConditionOfPoseSet(ToOrientations(R_WS_home, a, d)).Worst();
        if (best.empty() || worst < best_worst - 1e-12) {
          best = d;
          best_worst = worst;
        }
      }
    }
  }
  const double limit = PayloadCalibrationParams{}.max_condition_number;
  if (!(best_worst <= limit)) {
    throw InputError("a max tilt of " + Num(max_tilt_rad * 180.0 / kPi) +
                     " deg gives at best a pose set with " + "condition number " + Num(best_worst) +
                     " > " + Num(limit) +
                     ", which the calibration would refuse: allow a larger tilt from home");
  }
  return ToOrientations(R_WS_home, a, best);
}

}  // namespace clever::calibration
