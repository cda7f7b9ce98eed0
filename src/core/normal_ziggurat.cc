#include "clever/core/normal_ziggurat.h"

namespace clever {

namespace {
double Density(double x) { return std::exp(-0.5 * x * x); }

/// A uniform number in (0, 1] from the top 53 bits of one draw (never 0: its log is taken).
double UnitOpenAtZero(std::mt19937_64& engine) {
  return (static_cast<double>(engine() >> 11U) + 1.0) * (1.0 / 9007199254740992.0);
}
}  // namespace

const NormalZiggurat& NormalZiggurat::Instance() {
  static const NormalZiggurat tables;
  return tables;
}

NormalZiggurat::NormalZiggurat() {
  // From the tail start down: layer i's width x_i times its height f(x_{i+1}) - f(x_i) is v.
  const double r = kTailStart, v = kLayerArea;
  x_[0] = v / Density(r);
  f_[0] = 0.0;  // the base layer starts at the axis (its wedge test is never used)
  x_[1] = r;
  f_[1] = Density(r);
  constexpr auto n = static_cast<std::size_t>(kLayers);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double f_next = f_[i] + v / x_[i];
    x_[i + 1] = std::sqrt(-2.0 * std::log(f_next));
    f_[i + 1] = f_next;
  }
  x_[n] = 0.0;
  f_[n] = 1.0;
}

bool NormalZiggurat::OffFastPath(std::mt19937_64& engine, std::size_t layer, double x,
                                 double* out) const {
  if (layer == 0) {
    // Beyond r (the base layer's part past the curve's rectangle has the tail's area): Marsaglia's
    // tail method, an exponential proposal of rate r accepted with probability exp(-a^2 / 2).
    for (;;) {
      const double a = -std::log(UnitOpenAtZero(engine)) / kTailStart;
      const double b = -std::log(UnitOpenAtZero(engine));
      if (b + b >= a * a) {
        *out = kTailStart + a;
        return true;
      }
    }
  }
  // The wedge between x_{i+1} and x_i: a height uniform in the layer, under the curve or not.
  const double u = static_cast<double>(engine() >> 11U) * kTwoToMinus53;
  if (f_[layer] + u * (f_[layer + 1] - f_[layer]) < Density(x)) {
    *out = x;
    return true;
  }
  return false;
}

}  // namespace clever
