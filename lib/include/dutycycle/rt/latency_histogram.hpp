#pragma once
// Latency percentiles over a run of any length in constant memory and without allocation per
// sample: a histogram of logarithmic bins, 100 per decade from 10 ns to 1000 s. A percentile
// is reported as the upper edge of the bin that holds its rank, so it is never below the true
// value and at most 2.33 % (one bin, 10^(1/100)) above it; the maximum is exact.
#include <array>
#include <cstdint>

namespace dutycycle {

class LatencyHistogram {
 public:
  static constexpr int bins_per_decade = 100;
  static constexpr double lowest_s = 1e-8;
  static constexpr int decades = 11;

  void record(double seconds);
  std::uint64_t count() const { return count_; }
  double max_s() const { return max_s_; }
  /// The q-quantile (0 < q ≤ 1): the smallest bin edge with at least ceil(q·count) samples at
  /// or below it; 0 when nothing was recorded.
  double quantile_s(double q) const;

 private:
  std::array<std::uint64_t, bins_per_decade * decades + 2> bins_{};  // + below and above the range
  std::uint64_t count_ = 0;
  double max_s_ = 0.0;
};

}  // namespace dutycycle
