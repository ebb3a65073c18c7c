#include "dutycycle/core/number_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <iterator>

#include <fmt/format.h>

namespace dutycycle {
namespace {

constexpr double powers_of_ten[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/// a·b = p + e exactly (Dekker's product by Veltkamp's split; no FMA needed), a, b ≥ 0.
void two_product(double a, double b, double& p, double& e) {
  constexpr double split = 134217729.0;  // 2^27 + 1
  p = a * b;
  double t = split * a;
  const double a_hi = t - (t - a), a_lo = a - a_hi;
  t = split * b;
  const double b_hi = t - (t - b), b_lo = b - b_hi;
  e = ((a_hi * b_hi - p) + a_hi * b_lo + a_lo * b_hi) + a_lo * b_lo;
}

/// The integer nearest to magnitude·10^decimals, exactly: the product is p + e without rounding,
/// p − round(p) is exact below 2^52, and only a product within 2^-50 of a half-integer (where a
/// tie would need fmt's rule) or one too large is left to fmt (false).
bool scaled_integer(double magnitude, int decimals, std::uint64_t& n) {
  if (decimals < 0 || decimals > 22) return false;
  double p, e;
  two_product(magnitude, powers_of_ten[decimals], p, e);
  if (!(p < 4503599627370496.0)) return false;  // 2^52; also NaN and infinities
  const double r = std::floor(p + 0.5);         // p + 0.5 is exact below 2^52
  const double s = (p - r) + e;                 // the residual, to 2^-54
  constexpr double margin = 0x1p-50;
  double n_double = r;
  if (s > 0.5 + margin)
    n_double = r + 1.0;
  else if (s < -0.5 - margin)
    n_double = r - 1.0;
  else if (!(std::fabs(s) < 0.5 - margin))
    return false;
  n = static_cast<std::uint64_t>(n_double);
  return true;
}

}  // namespace

void append_fixed(std::string& out, double value, int decimals) {
  std::uint64_t n = 0;
  if (scaled_integer(std::fabs(value), decimals, n)) {
    char digits[24];
    const auto end = std::to_chars(digits, digits + sizeof digits, n).ptr;
    const int count = static_cast<int>(end - digits);
    if (n != 0 && std::signbit(value)) out += '-';  // "-0.000" is zero
    if (count <= decimals) {                        // 0.00ddd
      out += '0';
      out += '.';
      out.append(static_cast<std::size_t>(decimals - count), '0');
      out.append(digits, end);
    } else {
      out.append(digits, end - decimals);
      if (decimals > 0) {
        out += '.';
        out.append(end - decimals, end);
      }
    }
    return;
  }
  // fmt's default formatting ignores the locale: '.' always.
  const std::size_t start = out.size();
  fmt::format_to(std::back_inserter(out), "{:.{}f}", value, decimals);
  if (out[start] == '-' && out.find_first_not_of("-0.", start) == std::string::npos)
    out.erase(start, 1);  // "-0.000" is zero
}

std::string format_fixed(double value, int decimals) {
  std::string text;
  append_fixed(text, value, decimals);
  return text;
}

}  // namespace dutycycle
