#pragma once
/// Standard normal numbers by the ziggurat method (Marsaglia and Tsang, "The ziggurat method for
/// generating random variables", 2000), over 256 layers of equal area under the half density
/// f(x) = exp(-x^2 / 2). One 64-bit draw gives the layer (bits 0-7), the sign (bit 8) and the
/// abscissa (bits 11-63, 53 bits): disjoint bits, so layer and abscissa are independent (the
/// correlation of the original, which took both from one 32-bit word, is absent).
///
/// Layer i >= 1 is the rectangle [0, x_i] x [f(x_i), f(x_{i+1})], layer 0 the base [0, x_0] x
/// [0, f(r)] with r = x_1 plus the tail beyond r (x_0 = v / f(r)); each has area v. A draw that
/// falls inside the next layer's width (x < x_{i+1}) lies under the curve and is returned as it
/// is: 98.5 % of draws, one 64-bit draw and a multiply. The rest test the wedge against f (one
/// exp) or, in the base layer, draw from the tail by Marsaglia's method (two logs a try); a
/// rejected draw starts again. The distribution is exactly the normal one up to the resolution of
/// the 53-bit abscissa; the numbers depend only on the engine's draws and the platform's exp and
/// log (the tables, computed once, and the 1.5 % of draws off the fast path).
#include <array>
#include <cmath>
#include <cstdint>
#include <random>

namespace clever {

class NormalZiggurat {
 public:
  static constexpr int kLayers = 256;
  /// r: where the tail begins (the right edge of layer 1), for 256 layers.
  static constexpr double kTailStart = 3.654152885361009;
  /// v: the area of each layer, r f(r) + the integral of f from r to infinity (both r and v solved
  /// to 25 digits so that the top layer ends at f = 1).
  static constexpr double kLayerArea = 0.004928673233974655;

  /// The tables, built on first use.
  static const NormalZiggurat& Instance();

  /// One number of mean 0 and standard deviation 1 from `engine`.
  double Draw(std::mt19937_64& engine) const {
    for (;;) {
      const std::uint64_t bits = engine();
      const auto layer = static_cast<std::size_t>(bits & 0xFFU);
      const bool negative = ((bits >> 8U) & 1U) != 0;
      const double x = static_cast<double>(bits >> 11U) * kTwoToMinus53 * x_[layer];
      if (x < x_[layer + 1]) return negative ? -x : x;
      double y = 0.0;
      if (OffFastPath(engine, layer, x, &y)) return negative ? -y : y;
    }
  }

  /// Layer boundary x_i, i in [0, kLayers] (x_0 the base layer's width, x_1 = r, x_kLayers = 0).
  [[nodiscard]] double x(int i) const { return x_[static_cast<std::size_t>(i)]; }
  /// f(x_i) (f(x_kLayers) = 1).
  [[nodiscard]] double f(int i) const { return f_[static_cast<std::size_t>(i)]; }

 private:
  static constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
  NormalZiggurat();
  /// The wedge test of layer `layer` for abscissa `x`, or a draw from the tail for layer 0:
  /// true with the accepted magnitude in `*out`, false for a rejected draw.
  bool OffFastPath(std::mt19937_64& engine, std::size_t layer, double x, double* out) const;

  std::array<double, kLayers + 1> x_{};
  std::array<double, kLayers + 1> f_{};
};

}  // namespace clever
