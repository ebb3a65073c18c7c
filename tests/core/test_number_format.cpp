// format_fixed / append_fixed: the exact integer fast path gives the same bytes as fmt's
// correctly rounded fixed notation (the previous implementation, kept here as the reference),
// including "-0.000" written as zero, near-ties, exact ties and values too large for the path.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <fmt/format.h>

#include "dutycycle/core/number_format.hpp"

namespace {

std::string reference(double value, int decimals) {
  std::string text = fmt::format("{:.{}f}", value, decimals);
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

}  // namespace

TEST_CASE("format_fixed: the same bytes as fmt's fixed notation for random values", "[number_format]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> exponent(-16.0, 18.0);
  int mismatches = 0;
  for (int i = 0; i < 300000; ++i) {
    const double magnitude = std::pow(10.0, exponent(rng));
    const double value = (rng() & 1) ? -magnitude : magnitude;
    const int decimals = static_cast<int>(rng() % 13);
    const std::string expected = reference(value, decimals);
    const std::string got = dutycycle::format_fixed(value, decimals);
    if (got != expected) {
      ++mismatches;
      INFO(fmt::format("{:.17g} with {} decimals: {} vs fmt {}", value, decimals, got, expected));
      CHECK(got == expected);
    }
  }
  CHECK(mismatches == 0);
}

TEST_CASE("format_fixed: near and exact ties, zero, signs, large and special values", "[number_format]") {
  std::vector<double> values{0.0,
                             -0.0,
                             0.5,
                             1.5,
                             2.5,
                             -2.5,
                             0.0078125,
                             1.0 / 1024,
                             0.0000005,
                             5e-7,
                             1e-7,
                             -1e-7,
                             4503599627370496.0,
                             1e17,
                             1e300,
                             -1e300,
                             123.4565,
                             0.125,
                             1e-310,
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN()};
  // Half-integers of every scale, and their neighbours one ulp away.
  for (int d = 0; d <= 12; ++d)
    for (const double k : {0.0, 1.0, 7.0, 12345.0, 987654321.0}) {
      const double tie = (k + 0.5) / std::pow(10.0, d);
      values.push_back(tie);
      values.push_back(std::nextafter(tie, 0.0));
      values.push_back(std::nextafter(tie, 1e300));
      values.push_back(-tie);
    }
  for (const double value : values)
    for (int decimals = 0; decimals <= 12; ++decimals) {
      CAPTURE(value, decimals);
      CHECK(dutycycle::format_fixed(value, decimals) == reference(value, decimals));
    }
  std::string out = "x=";
  dutycycle::append_fixed(out, -0.0000001, 6);
  out += ',';
  dutycycle::append_fixed(out, 15346.0279235, 6);
  CHECK(out == "x=0.000000," + reference(15346.0279235, 6));
}
