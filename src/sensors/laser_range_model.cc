#include "clever/sensors/laser_range_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "clever/core/error.h"
#include "clever/core/types.h"

namespace clever::sensors {
namespace {

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void Require(bool ok, const char* key, const std::string& what, double v) {
  if (!ok) throw InputError("", 0, std::string("laser.") + key, what + ", got " + Num(v));
}

constexpr double kDeg = kPi / 180.0;

}  // namespace

int LaserRangeModel::Params::RayCount() const {
  return static_cast<int>(std::lround(field_of_view_deg / angular_resolution_deg)) + 1;
}

double LaserRangeModel::Params::RayAngle_rad(int i) const {
  return (-0.5 * field_of_view_deg + i * angular_resolution_deg) * kDeg;
}

double LaserRangeModel::Params::LinePeriod_s() const {
  // One revolution of the mirror gives a 1-degree line; a finer line interlaces revolutions.
  const double revolutions = std::max(1.0, std::ceil(1.0 / angular_resolution_deg - 1e-9));
  return revolutions / mirror_rate_hz;
}

void LaserRangeModel::Params::Validate() const {
  Require(field_of_view_deg > 0.0 && field_of_view_deg < 360.0, "field_of_view_deg",
          "must be in (0, 360) deg", field_of_view_deg);
  Require(angular_resolution_deg > 0.0 && angular_resolution_deg <= field_of_view_deg,
          "angular_resolution_deg", "must be in (0, field_of_view_deg]", angular_resolution_deg);
  const double lines = field_of_view_deg / angular_resolution_deg;
  Require(std::abs(lines - std::round(lines)) < 1e-6, "angular_resolution_deg",
          "must divide field_of_view_deg (" + Num(field_of_view_deg) + ") into whole steps",
          angular_resolution_deg);
  Require(mirror_rate_hz > 0.0 && std::isfinite(mirror_rate_hz), "mirror_rate_hz",
          "must be finite and > 0", mirror_rate_hz);
  Require(min_range_m >= 0.0 && std::isfinite(min_range_m), "min_range_m",
          "must be finite and >= 0", min_range_m);
  Require(max_range_m > min_range_m && std::isfinite(max_range_m), "max_range_m",
          "must be finite and > min_range_m (" + Num(min_range_m) + ")", max_range_m);
  Require(range_sigma_m >= 0.0 && std::isfinite(range_sigma_m), "range_sigma_m",
          "must be finite and >= 0", range_sigma_m);
  Require(std::isfinite(range_bias_m), "range_bias_m", "must be finite", range_bias_m);
  Require(range_resolution_m >= 0.0 && std::isfinite(range_resolution_m), "range_resolution_m",
          "must be finite and >= 0", range_resolution_m);
  Require(dropout_probability >= 0.0 && dropout_probability < 1.0, "dropout_probability",
          "must be in [0, 1)", dropout_probability);
}

LaserRangeModel::LaserRangeModel(const Params& params, Rng rng) : params_(params), rng_(rng) {
  params_.Validate();
}

RangeReading LaserRangeModel::Measure(double true_range_m) {
  // Drawn for every beam, in this order, whatever the beam hits.
  const double u_dropout = rng_.Uniform(0.0, 1.0);
  // Box-Muller's numbers, as the scan tests and figures were made with (Rng::NormalBoxMuller).
  const double noise_m = rng_.NormalBoxMuller(0.0, params_.range_sigma_m);

  if (!(true_range_m >= 0.0) || true_range_m > params_.max_range_m)
    return {std::numeric_limits<double>::infinity(), RangeStatus::kNoReturn};
  if (true_range_m < params_.min_range_m)
    return {-std::numeric_limits<double>::infinity(), RangeStatus::kTooClose};
  if (u_dropout < params_.dropout_probability)
    return {std::numeric_limits<double>::quiet_NaN(), RangeStatus::kDropout};

  double r_m = true_range_m + params_.range_bias_m + noise_m;
  if (params_.range_resolution_m > 0.0)
    r_m = std::round(r_m / params_.range_resolution_m) * params_.range_resolution_m;
  return {std::max(r_m, 0.0), RangeStatus::kValid};
}

}  // namespace clever::sensors
