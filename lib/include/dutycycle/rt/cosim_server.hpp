#pragma once
// The co-simulation UDP server (model.md §12): one request datagram in, one reply out to its
// sender. Each peer (source address and port) has a model state of its own, so that nothing of
// one sender reaches another's reply; who may send is an allow list. A request that waited in
// the socket's queue longer than max_queue_ms is never integrated (fail-safe, status 0x80).
// Single-threaded, POSIX sockets; the peers' model states and the statistics are made before
// serving, so a run of any length allocates nothing per datagram.
#include <atomic>
#include <csignal>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <sys/socket.h>

#include "dutycycle/rt/cosim_stats.hpp"
#include "dutycycle/rt/rt_step.hpp"

namespace dutycycle {

struct CosimServerOptions {
  std::string listen = "127.0.0.1:5005";  ///< an IPv4 literal:port or [IPv6 literal]:port; port 0 picks one
  double watchdog_ms = 50.0;              ///< no integrated input from a peer for this long: its fail-safe
  /// A request older than this (kernel receive time stamp to its turn) is answered with the
  /// fail-safe and status 0x80, not integrated; default: the watchdog's period.
  std::optional<double> max_queue_ms;
  double peer_idle_s = 2.0;        ///< a peer without a datagram for this long is forgotten
  std::uint64_t max_peers = 4;     ///< peers served at once; a datagram from one more is counted, unanswered
  std::vector<std::string> allow;  ///< ADDR[/PREFIX] that may send; empty: loopback (loopback --listen only)
  std::optional<double> duration_s;            ///< stop by itself after this long
  std::optional<std::uint64_t> max_datagrams;  ///< stop by itself after this many datagrams in
};

/// The ranges of the server's options (the options table of cosim.md names them).
struct CosimServerLimits {
  static constexpr double max_period_ms = 3.6e6;  ///< watchdog and queue: at most an hour
  static constexpr double max_duration_s = 1e9;
  static constexpr double max_peer_idle_s = 3600.0;
  static constexpr std::uint64_t max_peers = 64;  ///< each holds a model state made at start
};

class CosimServer {
 public:
  /// Checks the options, makes `max_peers` model states with `make_step` and binds the socket.
  /// ParameterError naming the option (listen, allow, watchdog_ms, ...) for a bad value or a
  /// non-loopback address without an allow list; Error(unavailable) when it cannot be bound.
  CosimServer(const std::function<std::unique_ptr<RtStep>()>& make_step, const CosimServerOptions& options);
  ~CosimServer();
  CosimServer(const CosimServer&) = delete;
  CosimServer& operator=(const CosimServer&) = delete;

  /// The bound address as ADDR:PORT (the port the kernel chose for port 0).
  const std::string& local_address() const { return local_address_; }
  /// The option values in force (max_queue_ms resolved).
  const CosimServerOptions& options() const { return options_; }
  /// One of the peers' model states (all are alike): for the provenance.
  const RtStep& model() const;

  /// Serves until `stop` is set (from a signal handler), the duration has passed or the
  /// maximum count of datagrams has arrived. `wait_mask`: the signal mask while waiting for a
  /// datagram (ppoll), so a caller that blocks its stop signals elsewhere receives them only
  /// there and never misses one; null keeps the current mask.
  void run(const std::atomic<bool>& stop, const sigset_t* wait_mask = nullptr);

  const CosimStats& stats() const { return stats_; }

  /// ADDR/PREFIX of the allow list, in network byte order.
  struct AllowedNet {
    int family = 0;
    std::uint8_t bytes[16] = {};
    int prefix = 0;
  };

 private:
  struct Received;
  struct Peer {
    bool active = false;
    sockaddr_storage address{};
    std::unique_ptr<RtStep> step;
    bool live = false;          ///< integrated input within the watchdog's period
    bool fail_safe = false;     ///< the watchdog tripped; cleared by the next integrated sample
    bool trip_pending = false;  ///< tripped, and no reply has carried 0x2 yet (counted when one does)
    bool have_sequence = false;
    std::uint32_t last_sequence = 0;
    double last_input_s = 0.0;        ///< the last integrated sample's receive time (steady clock)
    double last_heard_s = 0.0;        ///< the last datagram's
    CosimPeerStats* stats = nullptr;  ///< its line in the statistics (null beyond their capacity)
    bool stalled = false;             ///< this batch holds a late request of it
    Received* newest = nullptr;       ///< this batch's newest fresh request of it (after a stall)
  };
  /// One datagram of a batch drained from the socket.
  struct Received {
    std::uint8_t bytes[request_datagram_size + 1];  // one byte more, so that an oversized one shows
    std::size_t size = 0;
    sockaddr_storage from{};
    socklen_t from_length = 0;
    double received_s = 0.0;  ///< steady clock when read
    double queued_s = 0.0;    ///< kernel receive time stamp to when read (0 without a stamp)
    RequestDatagram request;
    RequestCheck check = RequestCheck::ok;
    Peer* peer = nullptr;
    bool late = false, superseded = false;
  };

  void serve_batch(std::size_t count);
  void expire(double now_s);
  Peer* find_peer(const sockaddr_storage& from);
  bool free_peer() const;
  Peer* new_peer(const sockaddr_storage& from, socklen_t length, double now_s);
  bool allowed(const sockaddr_storage& from) const;

  CosimServerOptions options_;
  std::vector<AllowedNet> allow_;
  std::vector<Peer> peers_;
  std::vector<Received> batch_;
  int fd_ = -1;
  std::string local_address_;
  CosimStats stats_;
};

}  // namespace dutycycle
