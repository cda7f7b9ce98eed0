#pragma once
/// One visit list per configuration struct, used by every visitor: the strict YAML reader, the
/// resolved-YAML writer and the documentation generator. A struct opts in with a free function
///
///   template <class V> void VisitFields(V& v, MyParams& p) {
///     v.Field("f_c_hz", p.f_c_hz, "Hz", "control rate of the arm and platform bridges", Range(0.5,
///     1000));
///   }
///
/// found by argument-dependent lookup. Bounds are checked by the reader, so an out-of-range value
/// is reported with its file and line like any other bad input.
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace clever::scenario {

/// Closed or open interval on a number; also used for the length of a list.
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  ///< min itself is excluded
  bool max_open = false;

  [[nodiscard]] bool Contains(double x) const {
    return (min_open ? x > min : x >= min) && (max_open ? x < max : x <= max);
  }
  [[nodiscard]] std::string Describe() const;  ///< e.g. "in (0, 1000]"; empty when unbounded
};

inline Bounds Range(double lo, double hi) { return {lo, hi, false, false}; }
inline Bounds Positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
inline Bounds NonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
inline Bounds Unbounded() { return {}; }

/// Every time (a field in "s") is at most this far from zero, whatever its own bounds: 1e6 s is
/// 28 times the longest run (duration_s <= 36000) and keeps every tick count (t / dt, dt >= 1e-6
/// s) far inside std::int64_t, where a time of 1e16 s overflowed the conversion and the event
/// silently never came.
inline constexpr double kMaxTimeMagnitude_s = 1e6;

/// `b` with the limits every field of `unit` has (times: kMaxTimeMagnitude_s). Applied by every
/// visitor that checks or documents bounds.
inline Bounds WithUnitLimits(Bounds b, const char* unit) {
  if (unit != nullptr && unit[0] == 's' && unit[1] == '\0') {
    if (b.max > kMaxTimeMagnitude_s) b = {b.min, kMaxTimeMagnitude_s, b.min_open, false};
    if (b.min < -kMaxTimeMagnitude_s) b = {-kMaxTimeMagnitude_s, b.max, false, b.max_open};
  }
  return b;
}

/// Names of an enum's values for YAML, specialised next to each enum:
///   template <> struct EnumNames<Mode> { static const std::vector<std::pair<Mode, const char*>>&
///   Get(); };
template <class E>
struct EnumNames;

/// True when `T` has an `EnumNames` specialisation.
template <class T, class = void>
struct IsNamedEnum : std::false_type {};
template <class T>
struct IsNamedEnum<T, std::void_t<decltype(EnumNames<T>::Get())>> : std::true_type {};

template <class E>
const char* EnumToString(E value) {
  for (const auto& [v, name] : EnumNames<E>::Get()) {
    if (v == value) return name;
  }
  return "?";
}

template <class E>
std::string EnumChoices() {
  std::string out;
  for (const auto& [v, name] : EnumNames<E>::Get()) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

/// Levenshtein distance, for "did you mean" hints.
int EditDistance(const std::string& a, const std::string& b);
/// The closest of `candidates` to `word` if it is close enough to be a plausible typo, else "".
std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace clever::scenario
