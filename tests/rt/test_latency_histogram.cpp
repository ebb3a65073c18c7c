// The server's latency percentiles: never below the exact order statistic, at most one bin
// (10^(1/100), 2.33 %) above it; the maximum exact.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "dutycycle/rt/latency_histogram.hpp"

using dutycycle::LatencyHistogram;

TEST_CASE("latency histogram: percentiles bracket the exact order statistics", "[rt]") {
  std::mt19937_64 random(7);
  std::lognormal_distribution<double> latency(std::log(20e-6), 0.8);  // around 20 us, a long tail
  std::vector<double> samples;
  LatencyHistogram h;
  for (int i = 0; i < 100000; ++i) {
    const double s = latency(random);
    samples.push_back(s);
    h.record(s);
  }
  std::sort(samples.begin(), samples.end());
  const double bin = std::pow(10.0, 1.0 / LatencyHistogram::bins_per_decade);
  for (const double q : {0.5, 0.9, 0.99, 0.999, 0.9999}) {
    const auto rank = static_cast<std::size_t>(std::ceil(q * samples.size()));
    const double exact = samples[rank - 1];
    INFO("q = " << q);
    CHECK(h.quantile_s(q) >= exact);
    CHECK(h.quantile_s(q) <= exact * bin * (1 + 1e-12));
  }
  CHECK(h.count() == samples.size());
  CHECK(h.max_s() == samples.back());
  CHECK(h.quantile_s(1.0) == samples.back());
}

TEST_CASE("latency histogram: edge cases", "[rt]") {
  LatencyHistogram h;
  CHECK(h.quantile_s(0.99) == 0.0);
  h.record(-1.0);  // a clock step backwards counts as no time
  h.record(0.0);
  h.record(5e3);  // beyond the last decade
  CHECK(h.count() == 3);
  LatencyHistogram huge;
  huge.record(1e300);
  huge.record(std::numeric_limits<double>::infinity());
  CHECK(huge.quantile_s(0.5) == std::numeric_limits<double>::infinity());
  CHECK(h.quantile_s(0.5) <= LatencyHistogram::lowest_s);
  CHECK(h.quantile_s(1.0) == 5e3);
  LatencyHistogram one;
  one.record(1e-4);  // exactly on a bin edge
  CHECK(one.quantile_s(0.5) == 1e-4);
  // The rank rounds up (the order statistic ⌈q·n⌉): of three samples a decade apart, the median
  // is the second (rank ⌈1.5⌉ = 2) and the 0.4 quantile the second too (⌈1.2⌉), never the first.
  LatencyHistogram three;
  for (const double s : {1e-5, 1e-4, 1e-3}) three.record(s);
  const double bin = std::pow(10.0, 1.0 / LatencyHistogram::bins_per_decade);
  for (const double q : {0.4, 0.5}) {
    INFO("q = " << q);
    CHECK(three.quantile_s(q) >= 1e-4);
    CHECK(three.quantile_s(q) <= 1e-4 * bin);
  }
}
