#include "clever/calibration/payload_calibration.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "clever/calibration/payload_regressor.h"
#include "clever/core/error.h"

namespace clever::calibration {
namespace {

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", x);
  return buf;
}

std::string Vec(const Eigen::Vector3d& v) {
  // Round to the printed precision first so that -0.0001 prints as 0.000, not -0.000.
  const Eigen::Vector3d r = (v * 1000.0).array().round() / 1000.0 + 0.0;
  char buf[96];
  std::snprintf(buf, sizeof(buf), "(%.3f, %.3f, %.3f)", r.x() + 0.0, r.y() + 0.0, r.z() + 0.0);
  return buf;
}

std::string Deg(double angle_rad) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", angle_rad * 180.0 / kPi);
  return buf;
}

// Axes come out of an SVD with either sign: make the largest component positive so messages are
// reproducible.
Eigen::Vector3d SignFixed(const Eigen::Vector3d& v) {
  Eigen::Index i = 0;
  v.cwiseAbs().maxCoeff(&i);
  return v(i) < 0.0 ? Eigen::Vector3d(-v) : v;
}

std::string ConditionText(const char* which, double cond, double limit) {
  return std::string(which) + " design matrix condition number " +
         (std::isfinite(cond) ? Num(cond) : std::string("infinite")) + " > " + Num(limit);
}

// Any unit vector perpendicular to v (|v| = 1).
Eigen::Vector3d Perpendicular(const Eigen::Vector3d& v) {
  const Eigen::Vector3d helper =
      std::abs(v.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return v.cross(helper).normalized();
}

void CheckSamples(const std::vector<CalibrationSample>& samples) {
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const CalibrationSample& s = samples[i];
    const double orthogonality_error =
        (s.R_WS.transpose() * s.R_WS - Eigen::Matrix3d::Identity()).norm();
    if (!s.R_WS.allFinite() || orthogonality_error > 1e-6 || s.R_WS.determinant() < 0.0) {
      throw InputError("calibration sample " + std::to_string(i) +
                       ": R_WS is not a rotation (|R^T R - I| = " + Num(orthogonality_error) +
                       ", det = " + Num(s.R_WS.determinant()) + ")");
    }
    if (!s.reading_S.force_N.allFinite() || !s.reading_S.torque_Nm.allFinite()) {
      throw InputError("calibration sample " + std::to_string(i) + ": the reading is not finite");
    }
  }
}

// Mean gravity direction in S (the first one when they cancel) and the largest angle of any from
// it.
void GravitySpread(const std::vector<CalibrationSample>& samples, Eigen::Vector3d* mean_S,
                   double* max_angle_rad) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& s : samples) sum += GravityDirection_S(s.R_WS);
  *mean_S = sum.norm() > 1e-9 ? Eigen::Vector3d(sum.normalized())
                              : GravityDirection_S(samples.front().R_WS);
  *max_angle_rad = 0.0;
  for (const auto& s : samples) {
    const double c = std::clamp(GravityDirection_S(s.R_WS).dot(*mean_S), -1.0, 1.0);
    *max_angle_rad = std::max(*max_angle_rad, std::acos(c));
  }
}

struct LeastSquares {
  Eigen::VectorXd x;
  double condition_number = 0.0;
  Eigen::VectorXd weakest_direction;  // right singular vector of the smallest singular value
};

LeastSquares Solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  LeastSquares out;
  const double s_min = s(s.size() - 1);
  out.condition_number = s_min > 0.0 ? s(0) / s_min : std::numeric_limits<double>::infinity();
  out.weakest_direction = svd.matrixV().col(A.cols() - 1);
  out.x = svd.solve(b);
  return out;
}

void FillResiduals(const std::vector<CalibrationSample>& samples,
                   PayloadCalibrationResult* result) {
  double sum_f2 = 0.0, sum_t2 = 0.0;
  result->residuals_S.clear();
  result->residuals_S.reserve(samples.size());
  for (const auto& s : samples) {
    const Wrench r = ExternalWrench_S(result->estimate, s.R_WS, s.reading_S);
    sum_f2 += r.force_N.squaredNorm();
    sum_t2 += r.torque_Nm.squaredNorm();
    result->residuals_S.push_back(r);
  }
  const double n = static_cast<double>(samples.size());
  result->rms_force_residual_N = std::sqrt(sum_f2 / n);
  result->rms_torque_residual_Nm = std::sqrt(sum_t2 / n);
}

void CheckMass(double mass_kg, const PayloadCalibrationParams& params) {
  if (!(mass_kg >= params.min_mass_kg)) {
    throw InputError("estimated mass " + Num(mass_kg) + " kg is below " + Num(params.min_mass_kg) +
                     " kg: the readings may use the opposite sign convention (expected: the wrench "
                     "the arm exerts "
                     "on the gripper, +m g along S's z when z points up)");
  }
}

}  // namespace

void PayloadCalibrationParams::Validate() const {
  if (!(max_condition_number > 1.0)) {
    throw InputError("max_condition_number must be > 1, got " + Num(max_condition_number));
  }
  if (!(min_mass_kg > 0.0)) throw InputError("min_mass_kg must be > 0, got " + Num(min_mass_kg));
}

PayloadCalibrationResult CalibratePayload(const std::vector<CalibrationSample>& samples,
                                          const PayloadCalibrationParams& params) {
  params.Validate();
  const int n = static_cast<int>(samples.size());
  if (n < 3) {
    throw InputError(
        "payload calibration needs at least 3 orientations, got " + std::to_string(n) + ": add " +
        std::to_string(3 - n) +
        " more with a different gravity direction in the sensor frame (6 or more recommended)");
  }
  CheckSamples(samples);

  Eigen::MatrixXd A_force(3 * n, 4), A_torque(3 * n, 6);
  Eigen::VectorXd b_force(3 * n), b_torque(3 * n);
  for (int i = 0; i < n; ++i) {
    A_force.middleRows<3>(3 * i) = ForceRegressor(samples[i].R_WS);
    A_torque.middleRows<3>(3 * i) = TorqueRegressor(samples[i].R_WS);
    b_force.segment<3>(3 * i) = samples[i].reading_S.force_N;
    b_torque.segment<3>(3 * i) = samples[i].reading_S.torque_Nm;
  }

  const LeastSquares force = Solve(A_force, b_force);
  if (!(force.condition_number <= params.max_condition_number)) {
    Eigen::Vector3d mean_S;
    double spread_rad = 0.0;
    GravitySpread(samples, &mean_S, &spread_rad);
    throw InputError(
        "the " + std::to_string(n) + " orientations keep gravity within " + Deg(spread_rad) +
        " deg of one direction in the sensor frame, " + Vec(mean_S) +
        ", so the mass cannot be told from the force bias (" +
        ConditionText("force", force.condition_number, params.max_condition_number) +
        "): add an orientation that tilts the gravity direction in S away from that direction "
        "(30 deg or more)");
  }
  const LeastSquares torque = Solve(A_torque, b_torque);
  if (!(torque.condition_number <= params.max_condition_number)) {
    Eigen::Vector3d mean_S;
    double spread_rad = 0.0;
    GravitySpread(samples, &mean_S, &spread_rad);
    const Eigen::Vector3d weak_axis_S = SignFixed(torque.weakest_direction.tail<3>().normalized());
    Eigen::Vector3d normal_S = weak_axis_S.cross(mean_S);
    normal_S = SignFixed(normal_S.norm() > 1e-6 ? Eigen::Vector3d(normal_S.normalized())
                                                : Perpendicular(weak_axis_S));
    throw InputError("the " + std::to_string(n) +
                     " orientations leave gravity in one plane in the sensor frame " + "(normal " +
                     Vec(normal_S) +
                     "), with too little spread in it to find the centre of gravity " + "along " +
                     Vec(weak_axis_S) + " (" +
                     ConditionText("torque", torque.condition_number, params.max_condition_number) +
                     "): add an orientation with the gravity direction out of that plane");
  }

  PayloadCalibrationResult result;
  result.force_condition_number = force.condition_number;
  result.torque_condition_number = torque.condition_number;
  const double weight_N = force.x(3);  // m g
  result.estimate.f_bias_N = force.x.head<3>();
  result.estimate.mass_kg = weight_N / kGravity_mps2;
  CheckMass(result.estimate.mass_kg, params);
  result.estimate.t_bias_Nm = torque.x.head<3>();
  result.estimate.com_S_m = torque.x.tail<3>() / weight_N;  // (m g c_S) / (m g)
  FillResiduals(samples, &result);
  return result;
}

PayloadCalibrationResult CalibrateMassOnly(const std::vector<CalibrationSample>& samples,
                                           const SensorBias& fixed_bias,
                                           const PayloadCalibrationParams& params) {
  params.Validate();
  const int n = static_cast<int>(samples.size());
  if (n < 2) {
    throw InputError(
        "mass-only re-calibration needs at least 2 orientations with non-parallel gravity "
        "directions "
        "in the sensor frame, got " +
        std::to_string(n) + ": add an orientation that tilts the gripper (30 deg or more)");
  }
  CheckSamples(samples);

  // Force rows: f_S - f_bias = -d_S (m g); one column, so its condition number is 1 and
  // m g = sum(-d_S . (f_S - f_bias)) / n (|d_S| = 1).
  double weight_sum_N = 0.0;
  Eigen::MatrixXd A_torque(3 * n, 3);
  Eigen::VectorXd b_torque(3 * n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d_S = GravityDirection_S(samples[i].R_WS);
    weight_sum_N += -d_S.dot(samples[i].reading_S.force_N - fixed_bias.f_bias_N);
    A_torque.middleRows<3>(3 * i) = Skew(d_S);
    b_torque.segment<3>(3 * i) = samples[i].reading_S.torque_Nm - fixed_bias.t_bias_Nm;
  }
  const LeastSquares torque = Solve(A_torque, b_torque);
  if (!(torque.condition_number <= params.max_condition_number)) {
    Eigen::Vector3d mean_S;
    double spread_rad = 0.0;
    GravitySpread(samples, &mean_S, &spread_rad);
    throw InputError(
        "the " + std::to_string(n) + " orientations keep gravity within " + Deg(spread_rad) +
        " deg of " + Vec(mean_S) +
        " in the sensor frame, so the centre of gravity along that axis is undetermined (" +
        ConditionText("torque", torque.condition_number, params.max_condition_number) +
        "): add an orientation that tilts the gravity direction in S away from that axis "
        "(30 deg or more)");
  }

  PayloadCalibrationResult result;
  result.force_condition_number = 1.0;
  result.torque_condition_number = torque.condition_number;
  const double weight_N = weight_sum_N / n;
  result.estimate.f_bias_N = fixed_bias.f_bias_N;
  result.estimate.t_bias_Nm = fixed_bias.t_bias_Nm;
  result.estimate.mass_kg = weight_N / kGravity_mps2;
  CheckMass(result.estimate.mass_kg, params);
  result.estimate.com_S_m = torque.x / weight_N;
  FillResiduals(samples, &result);
  return result;
}

}  // namespace clever::calibration
