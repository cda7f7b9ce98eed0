#pragma once
/// The sweep file: a base scenario, the parameters to vary and how to sample them, repeats with
/// different seeds and the metrics to collect. Read with the scenario layer's strict YAML reader,
/// so a bad sweep file is an InputError naming the file, the line and the key (docs/sweeps.md).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "clever/scenario/field_visit.h"

namespace clever::sweep {

enum class Sampling { kGrid, kRandom, kLatinHypercube };

/// `grid: {from, to, count}`: `count` evenly spaced values, both ends included.
struct GridSpec {
  double from = 0;
  double to = 0;
  int count = 0;
};
/// `uniform: {low, high}`.
struct UniformSpec {
  double low = 0;
  double high = 0;
};
/// `normal: {mean, std}`.
struct NormalSpec {
  double mean = 0;
  double std = 0;
};

/// One varied scenario key. Exactly one of `values`, `grid`, `uniform`, `normal` is given.
struct ParameterSpec {
  enum class Kind { kValues, kGrid, kUniform, kNormal };
  std::string key;                  ///< scenario key path, as for `clever run --set`
  std::vector<std::string> values;  ///< YAML scalars, passed on as written
  GridSpec grid;
  UniformSpec uniform;
  NormalSpec normal;
  Kind kind = Kind::kValues;  ///< set by LoadSweepSpec from the key that is present
  int line = 0;               ///< 1-based line of the entry in the sweep file, for messages
};

struct SweepSpec {
  std::string name;              ///< default: the sweep file name without extension(s)
  std::string base;              ///< base scenario, relative to the sweep file
  std::vector<std::string> set;  ///< fixed `key=value` overrides applied to every variant
  std::vector<ParameterSpec> parameters;
  Sampling sampling = Sampling::kGrid;
  int samples = 0;         ///< number of points for random and latin_hypercube
  std::uint64_t seed = 1;  ///< seed of the random and latin_hypercube draws
  int repeats = 1;         ///< runs per point; repeat r sets the scenario `seed` to base seed + r
  std::vector<std::string> metrics;  ///< summary metrics to collect; empty: all

  std::string source_file;  ///< the sweep file as given
  std::string base_path;    ///< `base` resolved against the sweep file's directory
};

/// Reads and checks a sweep file (keys, types, bounds, one sampling per parameter, sampling
/// consistent with the parameters). Does not look at the base scenario: see MakePlan.
SweepSpec LoadSweepSpec(const std::string& path);

}  // namespace clever::sweep

namespace clever::scenario {

template <>
struct EnumNames<sweep::Sampling> {
  static const std::vector<std::pair<sweep::Sampling, const char*>>& Get() {
    static const std::vector<std::pair<sweep::Sampling, const char*>> names = {
        {sweep::Sampling::kGrid, "grid"},
        {sweep::Sampling::kRandom, "random"},
        {sweep::Sampling::kLatinHypercube, "latin_hypercube"}};
    return names;
  }
};

}  // namespace clever::scenario

namespace clever::sweep {

template <class V>
void VisitFields(V& v, GridSpec& g) {
  v.Field("from", g.from, "", "first value");
  v.Field("to", g.to, "", "last value");
  v.Field("count", g.count, "", "number of values, ends included", scenario::Range(1, 1e6));
}
template <class V>
void VisitFields(V& v, UniformSpec& u) {
  v.Field("low", u.low, "", "lower end");
  v.Field("high", u.high, "", "upper end");
}
template <class V>
void VisitFields(V& v, NormalSpec& n) {
  v.Field("mean", n.mean, "", "mean");
  v.Field("std", n.std, "", "standard deviation", scenario::NonNegative());
}
template <class V>
void VisitFields(V& v, ParameterSpec& p) {
  v.Field("key", p.key, "", "scenario key path, as for --set");
  v.Field("values", p.values, "", "list of values (YAML scalars)");
  v.Field("grid", p.grid, "", "evenly spaced values {from, to, count}");
  v.Field("uniform", p.uniform, "", "uniform distribution {low, high}");
  v.Field("normal", p.normal, "", "normal distribution {mean, std}");
}
template <class V>
void VisitFields(V& v, SweepSpec& s) {
  v.Field("name", s.name, "", "sweep name; default: the file name");
  v.Field("base", s.base, "", "base scenario file, relative to the sweep file");
  v.Field("set", s.set, "", "fixed key=value overrides for every variant");
  v.Field("parameters", s.parameters, "", "the varied keys", scenario::Range(1, 1000));
  v.Field("sampling", s.sampling, "", "grid, random or latin_hypercube");
  v.Field("samples", s.samples, "", "number of points (random, latin_hypercube)",
          scenario::Range(1, 1e7));
  v.Field("seed", s.seed, "", "seed of the random draws");
  v.Field("repeats", s.repeats, "", "runs per point, with scenario seeds base + 0..repeats-1",
          scenario::Range(1, 1e6));
  v.Field("metrics", s.metrics, "", "summary metrics to collect; empty: all");
}

}  // namespace clever::sweep
