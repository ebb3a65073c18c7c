#pragma once
// What the co-simulation server counts and times while it runs (model.md §12), and the JSON
// document it writes on exit (schemas/dutycycle-rt-stats.schema.json).
#include <array>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "dutycycle/rt/datagram.hpp"
#include "dutycycle/rt/latency_histogram.hpp"

namespace dutycycle {

struct CosimStats {
  std::uint64_t datagrams_in = 0, datagrams_out = 0;
  std::uint64_t integrated = 0;    ///< stepped the model
  std::uint64_t stale = 0;         ///< answered, not integrated: sequence or time not increasing
  std::uint64_t out_of_range = 0;  ///< answered with input_error: a value beyond model.md §12's ranges
  std::uint64_t send_errors = 0;   ///< replies the socket refused (counted, never retried)
  std::uint64_t internal_errors = 0;
  std::uint64_t watchdog_trips = 0;
  /// Per RequestCheck: the dropped (malformed) and the answered-with-input_error datagrams.
  std::array<std::uint64_t, 8> by_check{};
  LatencyHistogram compute;          ///< the model's step
  LatencyHistogram receive_to_send;  ///< from recvfrom's return to sendto's return
  double run_s = 0.0;
  std::string stopped_by;  ///< "signal", "duration" or "max_datagrams"

  std::uint64_t count(RequestCheck check) const { return by_check[static_cast<std::size_t>(check)]; }
  /// Dropped unanswered: wrong size, magic (either byte order) or version.
  std::uint64_t malformed() const;
  /// Answered with input_error: a readable header with a bad field, or a value out of range.
  std::uint64_t input_errors() const;
};

/// The statistics document: counts, latency percentiles in µs, and what the server ran.
nlohmann::ordered_json cosim_stats_json(const CosimStats& stats, const std::string& listen,
                                        double watchdog_ms, const nlohmann::ordered_json& provenance);
/// One line for stderr.
std::string cosim_stats_summary(const CosimStats& stats);

}  // namespace dutycycle
