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

/// One peer's share of a run (a peer: one source address and port, one model state).
struct CosimPeerStats {
  std::array<char, 64> address{};  ///< ADDR:PORT or [IPv6]:PORT, NUL-terminated
  std::uint64_t datagrams_in = 0, datagrams_out = 0, integrated = 0, stale = 0, late = 0, superseded = 0,
                input_errors = 0, watchdog_trips = 0;
  bool forgotten = false;  ///< dropped after peer_idle_s without a datagram
};

struct CosimStats {
  /// Peers listed one by one in the statistics; more are counted in peers_seen only.
  static constexpr std::size_t listed_peers = 64;
  std::uint64_t datagrams_in = 0, datagrams_out = 0;
  std::uint64_t integrated = 0;    ///< stepped the model
  std::uint64_t stale = 0;         ///< answered, not integrated: sequence or time not increasing
  std::uint64_t out_of_range = 0;  ///< answered with input_error: a value beyond model.md §12's ranges
  std::uint64_t send_errors = 0;   ///< replies the socket refused (counted, never retried)
  std::uint64_t internal_errors = 0;
  /// Trips that a reply carried (status 0x2): a peer that falls silent for good, or a stop
  /// by signal, duration or count, ends its session and is no trip.
  std::uint64_t watchdog_trips = 0;
  std::uint64_t late = 0;  ///< answered with 0x80 and 0 bar: waited longer than max_queue_ms
  std::uint64_t superseded =
      0;  ///< answered with 0x1 and 0 bar: a newer request of its peer followed a stall
  std::uint64_t not_allowed = 0;       ///< from a source outside the allow list: no reply
  std::uint64_t beyond_max_peers = 0;  ///< from a new peer while max_peers were served: no reply
  std::uint64_t peers_seen = 0;
  std::array<CosimPeerStats, listed_peers> peers{};
  /// Per RequestCheck: the dropped (malformed) and the answered-with-input_error datagrams.
  std::array<std::uint64_t, 8> by_check{};
  LatencyHistogram compute;          ///< the model's step
  LatencyHistogram receive_to_send;  ///< from recvmsg's return to sendto's return
  LatencyHistogram queue;            ///< from the kernel's receive time stamp to sendto's return
  double run_s = 0.0;
  std::string stopped_by;  ///< "signal", "duration" or "max_datagrams"

  std::uint64_t count(RequestCheck check) const { return by_check[static_cast<std::size_t>(check)]; }
  /// Dropped unanswered: wrong size, magic (either byte order) or version.
  std::uint64_t malformed() const;
  /// Answered with input_error: a readable header with a bad field, or a value out of range.
  std::uint64_t input_errors() const;
};

/// The statistics document: counts, latency percentiles in µs, and what the server ran.
struct CosimServerOptions;
nlohmann::ordered_json cosim_stats_json(const CosimStats& stats, const std::string& listen,
                                        const CosimServerOptions& options,
                                        const nlohmann::ordered_json& provenance);
/// One line for stderr.
std::string cosim_stats_summary(const CosimStats& stats);

}  // namespace dutycycle
