#pragma once
// Locale-independent fixed-precision formatting: the same value always gives the same bytes.
#include <string>

namespace dutycycle {
/// Fixed notation with `decimals` digits after '.', never "-0.000".
std::string format_fixed(double value, int decimals);

/// Appends format_fixed(value, decimals) to `out`: the same bytes, without a temporary string.
void append_fixed(std::string& out, double value, int decimals);
}  // namespace dutycycle
