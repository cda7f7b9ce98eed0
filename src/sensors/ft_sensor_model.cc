#include "clever/sensors/ft_sensor_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "clever/core/error.h"

namespace clever::sensors {
namespace {
std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void RequireFinite(const Eigen::Vector3d& v, const char* key) {
  if (!v.allFinite()) throw InputError("", 0, key, "must be finite");
}

void RequireAtLeastZero(double v, const char* key) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw InputError("", 0, key, "must be finite and >= 0, got " + Num(v));
}

void RequirePositive(double v, const char* key) {
  if (!(v > 0.0)) throw InputError("", 0, key, "must be > 0, got " + Num(v));
}

ButterworthLowPass::Params FilterParams(const FtSensorModel::Params& p) {
  ButterworthLowPass::Params f;
  // When the filter is off the filters are never used; give them valid placeholder values.
  f.sample_rate_hz = p.sample_rate_hz;
  f.cutoff_hz = p.lowpass_cutoff_hz > 0.0 ? p.lowpass_cutoff_hz : 0.25 * p.sample_rate_hz;
  f.order = p.lowpass_order;
  return f;
}

std::array<ButterworthLowPass, 6> MakeFilters(const FtSensorModel::Params& p) {
  p.Validate();
  const ButterworthLowPass::Params f = FilterParams(p);
  return {ButterworthLowPass(f), ButterworthLowPass(f), ButterworthLowPass(f),
          ButterworthLowPass(f), ButterworthLowPass(f), ButterworthLowPass(f)};
}
}  // namespace

void FtSensorModel::Params::Validate() const {
  RequireFinite(bias_force_N, "bias_force_N");
  RequireFinite(bias_torque_Nm, "bias_torque_Nm");
  RequireAtLeastZero(noise_force_N, "noise_force_N");
  RequireAtLeastZero(noise_torque_Nm, "noise_torque_Nm");
  RequirePositive(range_force_N, "range_force_N");
  RequirePositive(range_torque_Nm, "range_torque_Nm");
  if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz)) {
    throw InputError("", 0, "sample_rate_hz", "must be finite and > 0, got " + Num(sample_rate_hz));
  }
  if (lowpass_cutoff_hz != 0.0 &&
      !(lowpass_cutoff_hz > 0.0 && lowpass_cutoff_hz < 0.5 * sample_rate_hz)) {
    throw InputError("", 0, "lowpass_cutoff_hz",
                     "must be 0 (off) or lie in (0, " + Num(0.5 * sample_rate_hz) +
                         ") Hz (below half the sample rate), got " + Num(lowpass_cutoff_hz));
  }
  if (lowpass_order != 1 && lowpass_order != 2) {
    throw InputError("", 0, "lowpass_order",
                     "must be 1 or 2, got " + std::to_string(lowpass_order));
  }
}

FtSensorModel::FtSensorModel(const Params& params, Rng rng)
    : params_(params),
      rng_(rng),
      filter_on_(params.lowpass_cutoff_hz > 0.0),
      filters_(MakeFilters(params)) {}

FtSensorModel::FtSensorModel(const Params& params, std::uint64_t seed)
    : FtSensorModel(params, Rng(seed, "ft_noise")) {}

Wrench FtSensorModel::Measure(const Wrench& ideal_S) {
  saturated_ = false;
  // Draw order is fixed (fx fy fz tx ty tz) so a seed gives the same numbers on every platform.
  const auto channel = [this](double ideal, double bias, double sd, double range, int i) {
    double v = ideal + bias + rng_.Normal(0.0, sd);
    if (std::abs(v) > range) {
      saturated_ = true;
      v = std::clamp(v, -range, range);
    }
    return filter_on_ ? filters_[static_cast<std::size_t>(i)].Filter(v) : v;
  };
  Wrench out_S;
  for (int a = 0; a < 3; ++a) {
    out_S.force_N[a] = channel(ideal_S.force_N[a], params_.bias_force_N[a], params_.noise_force_N,
                               params_.range_force_N, a);
  }
  for (int a = 0; a < 3; ++a) {
    out_S.torque_Nm[a] = channel(ideal_S.torque_Nm[a], params_.bias_torque_Nm[a],
                                 params_.noise_torque_Nm, params_.range_torque_Nm, 3 + a);
  }
  return out_S;
}

void FtSensorModel::Reset() {
  for (ButterworthLowPass& f : filters_) f.Reset();
  saturated_ = false;
}

}  // namespace clever::sensors
