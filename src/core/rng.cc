#include "clever/core/rng.h"

namespace clever {
namespace {
// FNV-1a, stable across platforms and runs (std::hash is not).
std::uint64_t Fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}
}  // namespace

Rng::Rng(std::uint64_t seed, const std::string& stream) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(Fnv1a(stream)),
                    static_cast<std::uint32_t>(Fnv1a(stream) >> 32)};
  engine_.seed(seq);
}

// Box-Muller on our own uniform draws: std::normal_distribution differs between standard libraries.
double Rng::NormalBoxMuller(double mean, double stddev) {
  if (stddev == 0.0) return mean;
  constexpr double kTwoPi = 6.283185307179586;
  double u1 = Uniform(0.0, 1.0);
  while (u1 <= 0.0) u1 = Uniform(0.0, 1.0);
  const double u2 = Uniform(0.0, 1.0);
  return mean + stddev * std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

double Rng::Uniform(double lo, double hi) {
  const double unit = static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
  return lo + (hi - lo) * unit;
}

}  // namespace clever
