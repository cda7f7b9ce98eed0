#pragma once
/// Expanding a sweep into its variants: a deterministic list, the same on every machine for the
/// same sweep file (the random draws use only a seeded 64-bit Mersenne Twister and our own
/// conversions).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "clever/sweep/sweep_spec.h"

namespace clever::sweep {

/// One `clever run`: a point of the parameter space and a repeat index.
struct Variant {
  int index = 0;
  std::string name;  ///< variant_0000, variant_0001, ... (at least 4 digits)
  int point = 0;     ///< index of the parameter point
  int repeat = 0;    ///< 0..repeats-1
  /// The varied keys with their values as passed to --set (shortest round-trip text for numbers).
  std::vector<std::pair<std::string, std::string>> parameters;
  /// Every --set assignment of this run: the sweep's fixed `set`, the parameters, then the seed
  /// when repeats > 1.
  std::vector<std::string> sets;
};

/// The variants of `spec`, points in order (grid: last parameter varies fastest), each point's
/// repeats consecutive. `base_seed` is the base scenario's seed (for repeats).
std::vector<Variant> GenerateVariants(const SweepSpec& spec, std::uint64_t base_seed);

/// The parameter points only (values as text), before repeats: exposed for tests.
std::vector<std::vector<std::string>> GeneratePoints(const SweepSpec& spec);

/// Uniform double in [0, 1) from the top 53 bits of a 64-bit draw.
double UnitFromBits(std::uint64_t bits);
/// Inverse of the standard normal CDF (Acklam's rational approximation with one Halley step);
/// `p` in (0, 1).
double InverseNormalCdf(double p);

/// "variant_0007" (4 digits, more when there are more than 10000 variants).
std::string VariantName(int index, int count);

}  // namespace clever::sweep
