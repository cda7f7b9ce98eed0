#pragma once
/// One number format for messages: three significant digits, a unit after every quantity, and
/// never a negative zero.
#include <string>

namespace clever {

/// Three significant digits, trailing zeros kept ("9.29", "0.980", "12.0", "1230"); magnitudes
/// below 1e-3 or from 1e6 on in exponent form ("1.50e-05"); zero, and anything that rounds to it,
/// as "0". NaN and infinities as "nan", "inf", "-inf".
std::string FormatNumber(double value);

/// FormatNumber(value) + " " + unit ("9.29 s"); a unit starting with 'x' or '%' follows without a
/// space ("9.29x").
std::string FormatQuantity(double value, const std::string& unit);

/// Fixed decimals for a display whose layout must not jump (the video's text panel): "0.300",
/// and "0.000", never "-0.000", for a small negative value.
std::string FormatFixed(double value, int decimals);

}  // namespace clever
