#include "clever/sweep/variants.h"

#include <cmath>
#include <cstdio>

#include "clever/core/error.h"
#include "clever/core/rng.h"
#include "clever/scenario/yaml_writer.h"

namespace clever::sweep {

namespace {

constexpr double kMaxVariants = 1e7;

std::vector<std::string> GridValues(const GridSpec& g) {
  std::vector<std::string> out;
  for (int i = 0; i < g.count; ++i) {
    const double x = i == g.count - 1 && g.count > 1
                         ? g.to
                         : g.from + (g.to - g.from) * static_cast<double>(i) /
                                        static_cast<double>(std::max(1, g.count - 1));
    out.push_back(scenario::ShortestDouble(x));
  }
  return out;
}

/// Discrete choices of a parameter (values or grid); empty for a distribution.
std::vector<std::string> Choices(const ParameterSpec& p) {
  if (p.kind == ParameterSpec::Kind::kValues) return p.values;
  if (p.kind == ParameterSpec::Kind::kGrid) return GridValues(p.grid);
  return {};
}

/// The parameter's value at quantile `u` in (0, 1).
std::string AtQuantile(const ParameterSpec& p, const std::vector<std::string>& choices, double u) {
  switch (p.kind) {
    case ParameterSpec::Kind::kValues:
    case ParameterSpec::Kind::kGrid: {
      const auto k = choices.size();
      auto i = static_cast<std::size_t>(std::floor(u * static_cast<double>(k)));
      if (i >= k) i = k - 1;
      return choices[i];
    }
    case ParameterSpec::Kind::kUniform:
      return scenario::ShortestDouble(p.uniform.low + u * (p.uniform.high - p.uniform.low));
    case ParameterSpec::Kind::kNormal:
      return scenario::ShortestDouble(p.normal.mean + p.normal.std * InverseNormalCdf(u));
  }
  return "";
}

}  // namespace

double UnitFromBits(std::uint64_t bits) {
  // Midpoints of 2^53 equal cells: never 0 or 1, so the inverse normal CDF stays finite.
  return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;
}

double InverseNormalCdf(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  double x = 0;
  if (p < kLow) {
    const double q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (p <= 1 - kLow) {
    const double q = p - 0.5;
    const double r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  } else {
    const double q = std::sqrt(-2 * std::log1p(-p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  // One Halley step brings the relative error from ~1e-9 to machine precision.
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2 * M_PI) * std::exp(x * x / 2);
  return x - u / (1 + x * u / 2);
}

std::string VariantName(int index, int count) {
  int digits = 4;
  for (int n = count - 1; n >= 10000; n /= 10) ++digits;
  char buf[48];
  std::snprintf(buf, sizeof(buf), "variant_%0*d", digits, index);
  return buf;
}

std::vector<std::vector<std::string>> GeneratePoints(const SweepSpec& spec) {
  const std::size_t np = spec.parameters.size();
  std::vector<std::vector<std::string>> choices(np);
  for (std::size_t j = 0; j < np; ++j) choices[j] = Choices(spec.parameters[j]);
  std::vector<std::vector<std::string>> points;

  if (spec.sampling == Sampling::kGrid) {
    double total = 1;
    for (const auto& c : choices) total *= static_cast<double>(c.size());
    if (total * spec.repeats > kMaxVariants) {
      throw InputError(spec.source_file, 0, "parameters",
                       "the grid has " + std::to_string(total) + " points x " +
                           std::to_string(spec.repeats) + " repeats: more than 1e7 variants");
    }
    std::vector<std::size_t> idx(np, 0);
    const auto n = static_cast<std::size_t>(total);
    for (std::size_t k = 0; k < n; ++k) {
      std::vector<std::string> pt(np);
      for (std::size_t j = 0; j < np; ++j) pt[j] = choices[j][idx[j]];
      points.push_back(std::move(pt));
      // Odometer: the last parameter varies fastest.
      for (std::size_t j = np; j-- > 0;) {
        if (++idx[j] < choices[j].size()) break;
        idx[j] = 0;
      }
    }
    return points;
  }

  const auto n = static_cast<std::size_t>(spec.samples);
  if (static_cast<double>(n) * spec.repeats > kMaxVariants) {
    throw InputError(spec.source_file, 0, "samples", "samples x repeats is more than 1e7 variants");
  }
  Rng rng(spec.seed, "sweep_sampling");
  points.assign(n, std::vector<std::string>(np));
  if (spec.sampling == Sampling::kRandom) {
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t j = 0; j < np; ++j) {
        points[k][j] = AtQuantile(spec.parameters[j], choices[j], UnitFromBits(rng.NextU64()));
      }
    }
    return points;
  }
  // Latin hypercube: per parameter, a random permutation of the n strata and a uniform jitter
  // inside each, so every stratum [s/n, (s+1)/n) of every parameter holds exactly one point.
  for (std::size_t j = 0; j < np; ++j) {
    std::vector<std::size_t> perm(n);
    for (std::size_t k = 0; k < n; ++k) perm[k] = k;
    for (std::size_t k = n; k-- > 1;) {  // Fisher-Yates
      auto r = static_cast<std::size_t>(UnitFromBits(rng.NextU64()) * static_cast<double>(k + 1));
      if (r > k) r = k;
      std::swap(perm[k], perm[r]);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const double u =
          (static_cast<double>(perm[k]) + UnitFromBits(rng.NextU64())) / static_cast<double>(n);
      points[k][j] = AtQuantile(spec.parameters[j], choices[j], u);
    }
  }
  return points;
}

std::vector<Variant> GenerateVariants(const SweepSpec& spec, std::uint64_t base_seed) {
  const auto points = GeneratePoints(spec);
  const int count = static_cast<int>(points.size()) * spec.repeats;
  std::vector<Variant> out;
  out.reserve(static_cast<std::size_t>(count));
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (int r = 0; r < spec.repeats; ++r) {
      Variant v;
      v.index = static_cast<int>(out.size());
      v.name = VariantName(v.index, count);
      v.point = static_cast<int>(k);
      v.repeat = r;
      v.sets = spec.set;
      for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
        v.parameters.emplace_back(spec.parameters[j].key, points[k][j]);
        v.sets.push_back(spec.parameters[j].key + "=" + points[k][j]);
      }
      if (spec.repeats > 1) {
        v.sets.push_back("seed=" + std::to_string(base_seed + static_cast<std::uint64_t>(r)));
      }
      out.push_back(std::move(v));
    }
  }
  return out;
}

}  // namespace clever::sweep
