#pragma once
/// The only source of randomness: every stream is seeded from the scenario seed and a stream name,
/// so adding a noise source never changes the numbers another one draws.
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "clever/core/normal_ziggurat.h"

namespace clever {

class Rng {
 public:
  /// `stream` separates independent sources (e.g. "ft_noise", "tremor") under one scenario seed.
  Rng(std::uint64_t seed, const std::string& stream);
  /// A normal number (NormalZiggurat: one 64-bit draw for 98.5 % of them); a standard deviation
  /// of 0 gives `mean` and draws nothing.
  double Normal(double mean, double stddev) {
    if (stddev == 0.0) return mean;
    return mean + stddev * ziggurat_->Draw(engine_);
  }
  /// The normal numbers of the Box-Muller transform (one log, sqrt and cos and two uniform draws
  /// each), which Normal() gave before the ziggurat: kept for the scan simulations
  /// (sensors::LaserRangeModel, perception's synthetic scans), whose tests and documented
  /// accuracies are of those numbers (docs/performance.md, "What changed"). Per-tick
  /// noise uses Normal().
  double NormalBoxMuller(double mean, double stddev);
  double Uniform(double lo, double hi);
  std::uint64_t NextU64() { return engine_(); }

 private:
  std::mt19937_64 engine_;
  const NormalZiggurat* ziggurat_ = &NormalZiggurat::Instance();
};

}  // namespace clever
