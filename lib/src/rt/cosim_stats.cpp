#include "dutycycle/rt/cosim_stats.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "dutycycle/core/version.hpp"
#include "dutycycle/rt/cosim_server.hpp"

namespace dutycycle {
namespace {

using oj = nlohmann::ordered_json;

oj latency_json(const LatencyHistogram& h) {
  return {{"count", h.count()},
          {"p50", h.quantile_s(0.5) * 1e6},
          {"p99", h.quantile_s(0.99) * 1e6},
          {"p99_9", h.quantile_s(0.999) * 1e6},
          {"max", h.max_s() * 1e6}};
}

}  // namespace

std::uint64_t CosimStats::malformed() const {
  return count(RequestCheck::wrong_size) + count(RequestCheck::wrong_magic) +
         count(RequestCheck::byte_swapped) + count(RequestCheck::wrong_version);
}

std::uint64_t CosimStats::input_errors() const {
  return count(RequestCheck::unknown_flags) + count(RequestCheck::reserved_not_zero) +
         count(RequestCheck::not_finite) + out_of_range;
}

oj cosim_stats_json(const CosimStats& s, const std::string& listen, const CosimServerOptions& options,
                    const oj& provenance) {
  oj malformed = oj::object(), input_errors = oj::object();
  for (const RequestCheck c : {RequestCheck::wrong_size, RequestCheck::wrong_magic,
                               RequestCheck::byte_swapped, RequestCheck::wrong_version})
    malformed[to_string(c)] = s.count(c);
  for (const RequestCheck c :
       {RequestCheck::unknown_flags, RequestCheck::reserved_not_zero, RequestCheck::not_finite})
    input_errors[to_string(c)] = s.count(c);
  input_errors["out_of_range"] = s.out_of_range;
  oj peers = oj::array();
  for (std::size_t i = 0; i < std::min<std::uint64_t>(s.peers_seen, CosimStats::listed_peers); ++i) {
    const CosimPeerStats& p = s.peers[i];
    peers.push_back({{"address", p.address.data()},
                     {"in", p.datagrams_in},
                     {"out", p.datagrams_out},
                     {"integrated", p.integrated},
                     {"stale", p.stale},
                     {"late", p.late},
                     {"superseded", p.superseded},
                     {"input_errors", p.input_errors},
                     {"watchdog_trips", p.watchdog_trips},
                     {"forgotten", p.forgotten}});
  }
  // The model's provenance names the chain it ran; the tool that ran it is this one.
  oj model = provenance;
  if (model.is_object() && model.contains("tool")) model["tool"] = "dutycycle-rt";
  return {{"$schema", "dutycycle-rt-stats.schema.json"},
          {"tool", "dutycycle-rt"},
          {"version", version},
          {"listen", listen},
          {"watchdog_ms", options.watchdog_ms},
          {"max_queue_ms", options.max_queue_ms.value_or(options.watchdog_ms)},
          {"peer_idle_s", options.peer_idle_s},
          {"max_peers", options.max_peers},
          {"stopped_by", s.stopped_by},
          {"run_s", s.run_s},
          {"datagrams",
           {{"in", s.datagrams_in},
            {"out", s.datagrams_out},
            {"integrated", s.integrated},
            {"stale", s.stale},
            {"late", s.late},
            {"superseded", s.superseded},
            {"input_errors", s.input_errors()},
            {"malformed", s.malformed()},
            {"send_errors", s.send_errors},
            {"internal_errors", s.internal_errors}}},
          {"malformed", malformed},
          {"input_errors", input_errors},
          {"refused", {{"not_allowed", s.not_allowed}, {"beyond_max_peers", s.beyond_max_peers}}},
          {"watchdog_trips", s.watchdog_trips},
          {"peers_seen", s.peers_seen},
          {"peers", peers},
          {"latency_us",
           {{"compute", latency_json(s.compute)},
            {"receive_to_send", latency_json(s.receive_to_send)},
            {"queue", latency_json(s.queue)},
            {"resolution",
             "log histogram, 100 bins per decade: a percentile is at most 2.33 % above the "
             "true value, never below; max exact"}}},
          {"provenance", model}};
}

std::string cosim_stats_summary(const CosimStats& s) {
  return fmt::format(
      "{} in, {} out, {} integrated, {} stale, {} late, {} superseded, {} input errors, {} malformed, {} "
      "refused, "
      "{} watchdog trips, {} peers; "
      "compute p50 {:.1f} p99 {:.1f} p99.9 {:.1f} max {:.1f} us; receive-to-send p50 {:.1f} p99 {:.1f} "
      "p99.9 {:.1f} max {:.1f} us; queue p99 {:.1f} max {:.1f} us",
      s.datagrams_in, s.datagrams_out, s.integrated, s.stale, s.late, s.superseded, s.input_errors(),
      s.malformed(), s.not_allowed + s.beyond_max_peers, s.watchdog_trips, s.peers_seen,
      s.compute.quantile_s(0.5) * 1e6, s.compute.quantile_s(0.99) * 1e6, s.compute.quantile_s(0.999) * 1e6,
      s.compute.max_s() * 1e6, s.receive_to_send.quantile_s(0.5) * 1e6,
      s.receive_to_send.quantile_s(0.99) * 1e6, s.receive_to_send.quantile_s(0.999) * 1e6,
      s.receive_to_send.max_s() * 1e6, s.queue.quantile_s(0.99) * 1e6, s.queue.max_s() * 1e6);
}

}  // namespace dutycycle
