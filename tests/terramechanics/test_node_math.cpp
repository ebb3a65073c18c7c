// The node loops' elementary functions (node_math.hpp) against the C library in long double,
// over the ranges the contact model uses them on, and the relative error they promise.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "dutycycle/terramechanics/node_math.hpp"

namespace {

using ld = long double;
constexpr double ulp = std::numeric_limits<double>::epsilon();  // 2^−52

/// The largest |f(x)/reference(x) − 1| in ulp over n points drawn by `draw`.
template <class Draw, class F, class Reference>
double worst_ulp(int n, Draw draw, F f, Reference reference) {
  std::mt19937_64 rng(11);
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    const double x = draw(std::generate_canonical<double, 53>(rng));
    const ld expected = reference(ld(x));
    if (expected == 0) continue;
    worst = std::max(worst, static_cast<double>(std::fabs((ld(f(x)) - expected) / expected)) / ulp);
  }
  return worst;
}

}  // namespace

TEST_CASE("sincos_quarter_pi: sin and cos on [-pi/4, pi/4] within 1 ulp", "[node_math]") {
  const auto draw = [](double u) { return (2 * u - 1) * 0.78539816339744830962; };
  const auto sine = [](double x) {
    double s, c;
    dutycycle::node_math::sincos_quarter_pi(x, s, c);
    return s;
  };
  const auto cosine = [](double x) {
    double s, c;
    dutycycle::node_math::sincos_quarter_pi(x, s, c);
    return c;
  };
  // 1 ulp: fdlibm's kernels are below 1 ulp on this range.
  CHECK(worst_ulp(200000, draw, sine, [](ld x) { return std::sin(x); }) <= 1.0);
  CHECK(worst_ulp(200000, draw, cosine, [](ld x) { return std::cos(x); }) <= 1.0);
  double s, c;
  dutycycle::node_math::sincos_quarter_pi(0.0, s, c);
  CHECK(s == 0.0);
  CHECK(c == 1.0);
}

TEST_CASE("log_normal: ln x within 1 ulp for positive normal x", "[node_math]") {
  using dutycycle::node_math::log_normal;
  const auto wide = [](double u) { return std::exp((2 * u - 1) * 700); };
  const auto near_one = [](double u) { return 1 + (u - 0.5) * 1e-3; };
  const auto profile = [](double u) { return 0.45 + 0.55 * u; };  // the edge profile's range
  // 1 ulp: fdlibm's e_log is below 1 ulp.
  CHECK(worst_ulp(200000, wide, log_normal, [](ld x) { return std::log(x); }) <= 1.0);
  CHECK(worst_ulp(200000, near_one, log_normal, [](ld x) { return std::log(x); }) <= 1.0);
  CHECK(worst_ulp(200000, profile, log_normal, [](ld x) { return std::log(x); }) <= 1.0);
  CHECK(log_normal(1.0) == 0.0);
  // 1e-15: the smallest normal number, exponent −1022 read from the bits.
  CHECK_THAT(log_normal(std::numeric_limits<double>::min()),
             Catch::Matchers::WithinRel(std::log(std::numeric_limits<double>::min()), 1e-15));
}

TEST_CASE("exp_normal and pow_normal: e^t within 1 ulp on [-708, 709], x^a within (1 + |a ln x|) ulp",
          "[node_math]") {
  using dutycycle::node_math::exp_normal;
  using dutycycle::node_math::pow_normal;
  const auto draw = [](double u) { return -708 + 1417 * u; };
  // 1 ulp: fdlibm's e_exp is below 1 ulp.
  CHECK(worst_ulp(200000, draw, exp_normal, [](ld t) { return std::exp(t); }) <= 1.0);
  CHECK(exp_normal(0.0) == 1.0);
  for (const double a : {0.11, 0.7, 1.01, 2.0}) {
    CAPTURE(a);
    const auto ratio = [](double u) { return 0.45 + 0.55 * u; };
    const auto f = [a](double x) { return pow_normal(x, a); };
    // (1 + |a ln x|) ulp with |a ln 0.45| ≤ 1.6, plus the rounding of a·ln x: 3 ulp.
    CHECK(worst_ulp(200000, ratio, f, [a](ld x) { return std::pow(x, ld(a)); }) <= 3.0);
  }
  CHECK(pow_normal(0.7, 0.0) == 1.0);
}

TEST_CASE("sinh_cosh: sinh and cosh on [0, 708] within 2 ulp, no cancellation near 0", "[node_math]") {
  for (const double top : {0.3, 5.0, 708.0}) {
    CAPTURE(top);
    const auto draw = [top](double u) { return top * u; };
    const auto sinh = [](double t) {
      double s, c;
      dutycycle::node_math::sinh_cosh(t, s, c);
      return s;
    };
    const auto cosh = [](double t) {
      double s, c;
      dutycycle::node_math::sinh_cosh(t, s, c);
      return c;
    };
    // 2 ulp: e^t within 1 ulp, then one division and one subtraction or the series.
    CHECK(worst_ulp(100000, draw, sinh, [](ld t) { return std::sinh(t); }) <= 2.0);
    CHECK(worst_ulp(100000, draw, cosh, [](ld t) { return std::cosh(t); }) <= 2.0);
  }
}
