#include "dutycycle/rt/latency_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace dutycycle {
namespace {
constexpr int inner_bins = LatencyHistogram::bins_per_decade * LatencyHistogram::decades;

/// Upper edge of bin i (bin 0 holds everything below lowest_s).
double upper_edge(int i) {
  return LatencyHistogram::lowest_s *
         std::pow(10.0, static_cast<double>(i) / LatencyHistogram::bins_per_decade);
}
}  // namespace

void LatencyHistogram::record(double seconds) {
  if (!(seconds >= 0)) seconds = 0;  // a clock that went backwards counts as no time
  int bin = 0;
  if (seconds > lowest_s) {
    const double position = std::log10(seconds / lowest_s) * bins_per_decade;
    bin = static_cast<int>(std::ceil(std::min(position, inner_bins + 1.0)));  // infinity stays in range
    // log10 rounding: keep the invariant upper_edge(bin - 1) < seconds <= upper_edge(bin)
    if (bin <= inner_bins && seconds > upper_edge(bin)) ++bin;
    if (bin > 1 && seconds <= upper_edge(bin - 1)) --bin;
  }
  ++bins_[static_cast<std::size_t>(bin)];
  ++count_;
  max_s_ = std::max(max_s_, seconds);
}

double LatencyHistogram::quantile_s(double q) const {
  if (count_ == 0) return 0.0;
  const auto rank =
      static_cast<std::uint64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (int i = 0; i <= inner_bins + 1; ++i) {
    seen += bins_[static_cast<std::size_t>(i)];
    // Beyond the last edge (or for the top rank) the exact maximum is the honest answer.
    if (seen >= std::max<std::uint64_t>(rank, 1))
      return std::min(i > inner_bins ? max_s_ : upper_edge(i), max_s_);
  }
  return max_s_;
}

}  // namespace dutycycle
