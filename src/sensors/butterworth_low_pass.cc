#include "clever/sensors/butterworth_low_pass.h"

#include <cmath>
#include <sstream>

#include "clever/core/error.h"
#include "clever/core/types.h"

namespace clever::sensors {
namespace {
std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

void ButterworthLowPass::Params::Validate() const {
  if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz)) {
    throw InputError("", 0, "sample_rate_hz", "must be finite and > 0, got " + Num(sample_rate_hz));
  }
  if (!(cutoff_hz > 0.0) || !(cutoff_hz < 0.5 * sample_rate_hz)) {
    throw InputError("", 0, "cutoff_hz",
                     "must lie in (0, " + Num(0.5 * sample_rate_hz) +
                         ") Hz (below half the sample rate), got " + Num(cutoff_hz));
  }
  if (order != 1 && order != 2) {
    throw InputError("", 0, "order", "must be 1 or 2, got " + std::to_string(order));
  }
}

ButterworthLowPass::ButterworthLowPass(const Params& params) : params_(params) {
  params_.Validate();
  // Pre-warped analog cutoff: with s = 2 fs (z-1)/(z+1), K = tan(pi fc / fs) puts the -3 dB point
  // at fc.
  const double K = std::tan(kPi * params_.cutoff_hz / params_.sample_rate_hz);
  if (params_.order == 1) {
    // H(s) = 1 / (1 + s/wc)  ->  H(z) = K (1 + z^-1) / ((1 + K) + (K - 1) z^-1).
    const double n = 1.0 / (1.0 + K);
    b0_ = K * n;
    b1_ = K * n;
    a1_ = (K - 1.0) * n;
  } else {
    // H(s) = 1 / (1 + sqrt2 s/wc + (s/wc)^2)  ->
    // H(z) = K^2 (1 + 2 z^-1 + z^-2) / ((1 + sqrt2 K + K^2) + 2 (K^2 - 1) z^-1 + (1 - sqrt2 K +
    // K^2) z^-2).
    const double r2 = std::sqrt(2.0);
    const double n = 1.0 / (1.0 + r2 * K + K * K);
    b0_ = K * K * n;
    b1_ = 2.0 * b0_;
    b2_ = b0_;
    a1_ = 2.0 * (K * K - 1.0) * n;
    a2_ = (1.0 - r2 * K + K * K) * n;
  }
}

double ButterworthLowPass::Filter(double x) {
  if (!primed_) {  // DC gain is 1, so "at rest on x" means every past input and output equals x.
    x1_ = x2_ = y1_ = y2_ = x;
    primed_ = true;
  }
  const double y = b0_ * x + b1_ * x1_ + b2_ * x2_ - a1_ * y1_ - a2_ * y2_;
  x2_ = x1_;
  x1_ = x;
  y2_ = y1_;
  y1_ = y;
  return y;
}

}  // namespace clever::sensors
