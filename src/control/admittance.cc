#include "clever/control/admittance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "clever/control/rotations.h"
#include "clever/core/error.h"

namespace clever::control {
namespace {

void RequireAtLeast(const std::string& name, double value, double bound, bool strict) {
  const bool ok = std::isfinite(value) && (strict ? value > bound : value >= bound);
  if (!ok) {
    throw InputError("Admittance." + name + " must be finite and " + (strict ? "> " : ">= ") +
                     std::to_string(bound) + ", got " + std::to_string(value));
  }
}

// exp(A) by scaling and squaring with a degree-18 Taylor series after scaling ||A|| below 1/2:
// the truncation error is below 0.5^19 / 19! ≈ 1e-23, far under double precision.
Eigen::Matrix3d Expm(const Eigen::Matrix3d& A) {
  const double norm = A.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Eigen::Matrix3d S = A / std::ldexp(1.0, squarings);
  Eigen::Matrix3d term = Eigen::Matrix3d::Identity(), sum = Eigen::Matrix3d::Identity();
  for (int k = 1; k <= 18; ++k) {
    term = term * S / k;
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return sum;
}

}  // namespace

void Admittance::Params::Validate() const {
  RequireAtLeast("f_c_hz", f_c_hz, 0.0, true);
  RequireAtLeast("v_max_mps", v_max_mps, 0.0, true);
  RequireAtLeast("omega_max_radps", omega_max_radps, 0.0, true);
  const char* axis_names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const std::string suffix = std::string("[") + axis_names[i] + "]";
    RequireAtLeast("mass_kg" + suffix, mass_kg[i], 0.0, true);
    RequireAtLeast("damping_Ns_per_m" + suffix, damping_Ns_per_m[i], 0.0, false);
    RequireAtLeast("stiffness_N_per_m" + suffix, stiffness_N_per_m[i], 0.0, false);
    RequireAtLeast("inertia_kgm2" + suffix, inertia_kgm2[i], 0.0, true);
    RequireAtLeast("damping_Nms_per_rad" + suffix, damping_Nms_per_rad[i], 0.0, false);
    RequireAtLeast("stiffness_Nm_per_rad" + suffix, stiffness_Nm_per_rad[i], 0.0, false);
  }
}

Admittance::Admittance(const Params& params) : params_(params) {
  params_.Validate();
  const double T_s = 1.0 / params_.f_c_hz;
  for (int i = 0; i < 6; ++i) {
    const bool rot = i >= 3;
    const int a = i % 3;
    const double M = rot ? params_.inertia_kgm2[a] : params_.mass_kg[a];
    const double D = rot ? params_.damping_Nms_per_rad[a] : params_.damping_Ns_per_m[a];
    const double K = rot ? params_.stiffness_Nm_per_rad[a] : params_.stiffness_N_per_m[a];
    // Zero-order hold: exp([[A, B], [0, 0]] T) = [[Ad, Bd], [0, 1]] with A = [[0, 1], [-K/M,
    // -D/M]], B = (0, 1/M).
    Eigen::Matrix3d augmented = Eigen::Matrix3d::Zero();
    augmented << 0.0, 1.0, 0.0,   //
        -K / M, -D / M, 1.0 / M,  //
        0.0, 0.0, 0.0;
    const Eigen::Matrix3d E = Expm(augmented * T_s);
    axis_[i].Ad = E.topLeftCorner<2, 2>();
    axis_[i].Bd = E.topRightCorner<2, 1>();
  }
}

Admittance::Result Admittance::Step(const TcpPose& current, const Wrench& user_P, double scale) {
  Result result;
  result.next = current;
  if (!std::isfinite(scale) || !user_P.force_N.allFinite() || !user_P.torque_Nm.allFinite() ||
      !current.r_P.allFinite() || !current.A_P.allFinite()) {
    state_ = State{};
    result.status = Status::kNonFiniteInput;
    return result;
  }
  const double s = std::clamp(scale, 0.0, 1.0);
  const double T_s = 1.0 / params_.f_c_hz;
  Vector6d error, force;
  error << current.r_P - reference_P_.r_P,
      RotationVector(current.A_P * reference_P_.A_P.transpose());
  force << s * user_P.force_N, s * user_P.torque_Nm;

  Vector6d delta = Vector6d::Zero();
  for (int i = 0; i < 6; ++i) {
    const bool enabled = i < 3 ? params_.axes.translation[i] : params_.axes.rotation[i - 3];
    if (!enabled) {
      state_.velocity_P[i] = 0.0;
      continue;
    }
    const double v_limit = i < 3 ? params_.v_max_mps : params_.omega_max_radps;
    const Eigen::Vector2d next =
        axis_[i].Ad * Eigen::Vector2d(error[i], state_.velocity_P[i]) + axis_[i].Bd * force[i];
    delta[i] = next[0] - error[i];
    double v = next[1];
    // Limits: the speed at the end of the period, and the mean speed over it.
    if (std::abs(v) > v_limit) {
      v = std::copysign(v_limit, v);
      result.saturated = true;
    }
    if (std::abs(delta[i]) > v_limit * T_s) {
      delta[i] = std::copysign(v_limit * T_s, delta[i]);
      result.saturated = true;
    }
    state_.velocity_P[i] = v;
  }
  result.next.r_P = current.r_P + delta.head<3>();
  result.next.A_P = RotationFromVector(delta.tail<3>()) * current.A_P;
  result.velocity_P = state_.velocity_P;
  return result;
}

}  // namespace clever::control
