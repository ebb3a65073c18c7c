#pragma once
// The co-simulation UDP server (model.md §12): one request datagram in, one reply out to its
// sender, on one RtStep. Single-threaded, POSIX sockets; the statistics are kept in constant
// memory, so a run of any length allocates nothing per datagram.
#include <atomic>
#include <csignal>
#include <cstdint>
#include <optional>
#include <string>

#include "dutycycle/rt/cosim_stats.hpp"
#include "dutycycle/rt/rt_step.hpp"

namespace dutycycle {

struct CosimServerOptions {
  std::string listen = "127.0.0.1:5005";  ///< an IPv4 literal:port or [IPv6 literal]:port; port 0 picks one
  double watchdog_ms = 50.0;              ///< no integrated input for this long: fail-safe
  std::optional<double> duration_s;       ///< stop by itself after this long
  std::optional<std::uint64_t> max_datagrams;  ///< stop by itself after this many datagrams in
};

class CosimServer {
 public:
  /// Binds the socket. ParameterError("listen") for an address that is not a literal with a
  /// port, Error(unavailable) when it cannot be bound (in use, not on this host).
  CosimServer(RtStep& step, const CosimServerOptions& options);
  ~CosimServer();
  CosimServer(const CosimServer&) = delete;
  CosimServer& operator=(const CosimServer&) = delete;

  /// The bound address as ADDR:PORT (the port the kernel chose for port 0).
  const std::string& local_address() const { return local_address_; }

  /// Serves until `stop` is set (from a signal handler), the duration has passed or the
  /// maximum count of datagrams has arrived. `wait_mask`: the signal mask while waiting for a
  /// datagram (ppoll), so a caller that blocks SIGINT/SIGTERM elsewhere receives them only
  /// there and never misses one; null keeps the current mask.
  void run(const std::atomic<bool>& stop, const sigset_t* wait_mask = nullptr);

  const CosimStats& stats() const { return stats_; }

 private:
  RtStep& step_;
  CosimServerOptions options_;
  int fd_ = -1;
  std::string local_address_;
  CosimStats stats_;
};

}  // namespace dutycycle
