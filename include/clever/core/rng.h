#pragma once
/// The only source of randomness: every stream is seeded from the scenario seed and a stream name,
/// so adding a noise source never changes the numbers another one draws.
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

namespace clever {

class Rng {
 public:
  /// `stream` separates independent sources (e.g. "ft_noise", "tremor") under one scenario seed.
  Rng(std::uint64_t seed, const std::string& stream);
  double Normal(double mean, double stddev);
  double Uniform(double lo, double hi);
  std::uint64_t NextU64() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace clever
