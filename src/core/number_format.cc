#include "clever/core/number_format.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace clever {
namespace {

std::string Printf(const char* format, int digits, double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, digits, value);
  return buf;
}

/// "-0.00" -> "0.00": a minus sign before nothing but zeros is dropped.
std::string DropNegativeZero(std::string s) {
  if (!s.empty() && s[0] == '-' && s.find_first_of("123456789") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace

std::string FormatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  const double a = std::abs(value);
  if (a == 0.0) return "0";
  if (a < 1e-3 || a >= 1e6) return Printf("%.*e", 2, value);
  int exponent = static_cast<int>(std::floor(std::log10(a)));
  // 9.996 rounds to 10.0, not 10.00: redo with the exponent of the rounded value.
  if (std::abs(std::stod(Printf("%.*e", 2, value))) >= std::pow(10.0, exponent + 1)) ++exponent;
  if (exponent >= 6) return Printf("%.*e", 2, value);
  const int decimals = exponent >= 2 ? 0 : 2 - exponent;
  if (exponent > 2) {
    const double scale = std::pow(10.0, exponent - 2);
    return DropNegativeZero(Printf("%.*f", 0, std::round(value / scale) * scale));
  }
  return DropNegativeZero(Printf("%.*f", decimals, value));
}

std::string FormatQuantity(double value, const std::string& unit) {
  if (unit.empty()) return FormatNumber(value);
  const bool attached = unit[0] == 'x' || unit[0] == '%';
  return FormatNumber(value) + (attached ? "" : " ") + unit;
}

std::string FormatFixed(double value, int decimals) {
  if (std::isnan(value)) return "nan";
  return DropNegativeZero(Printf("%.*f", decimals < 0 ? 0 : decimals, value));
}

}  // namespace clever
