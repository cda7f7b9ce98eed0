#pragma once
// Validation helpers shared by the operator layer's sources (not public API).
#include <cmath>
#include <sstream>
#include <string>

#include "clever/core/error.h"
#include "clever/core/types.h"

namespace clever::op::internal {

inline std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

inline void RequireFinite(double v, const std::string& key) {
  if (!std::isfinite(v)) throw InputError("", 0, key, "must be finite, got " + Num(v));
}

inline void RequirePositive(double v, const std::string& key) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError("", 0, key, "must be finite and > 0, got " + Num(v));
}

inline void RequireAtLeastZero(double v, const std::string& key) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw InputError("", 0, key, "must be finite and >= 0, got " + Num(v));
}

inline void RequireFinite(const Wrench& w, const std::string& key) {
  if (!w.force_N.allFinite()) throw InputError("", 0, key + ".force_N", "must be finite");
  if (!w.torque_Nm.allFinite()) throw InputError("", 0, key + ".torque_Nm", "must be finite");
}

}  // namespace clever::op::internal
