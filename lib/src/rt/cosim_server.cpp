#include "dutycycle/rt/cosim_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/csv_reader.hpp"
#include "dutycycle/rt/rt_status.hpp"

namespace dutycycle {
namespace {

struct SocketAddress {
  sockaddr_storage storage{};
  socklen_t length = 0;
};

/// Requests drained from the socket before any is answered: a 0.5 s stall at 1 kHz is 500.
constexpr std::size_t batch_capacity = 1024;

[[noreturn]] void bad_listen(const std::string& text, const std::string& why) {
  throw_parameter("listen", fmt::format("\"{}\": {}", text, why));
}

/// "A.B.C.D" or "[IPv6]" (brackets optional where `brackets` is false): literals only, never a
/// name to resolve. False if it is neither.
bool parse_host(std::string host, bool brackets, SocketAddress& a) {
  const bool v6 = brackets ? host.size() >= 2 && host.front() == '[' && host.back() == ']'
                           : host.find(':') != std::string::npos;
  if (v6) {
    if (brackets) host = host.substr(1, host.size() - 2);
    auto* in6 = reinterpret_cast<sockaddr_in6*>(&a.storage);
    in6->sin6_family = AF_INET6;
    a.length = sizeof(sockaddr_in6);
    return inet_pton(AF_INET6, host.c_str(), &in6->sin6_addr) == 1;
  }
  auto* in4 = reinterpret_cast<sockaddr_in*>(&a.storage);
  in4->sin_family = AF_INET;
  a.length = sizeof(sockaddr_in);
  return inet_pton(AF_INET, host.c_str(), &in4->sin_addr) == 1;
}

/// "A.B.C.D:PORT" or "[IPv6]:PORT".
SocketAddress parse_listen(const std::string& text) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos)
    bad_listen(text, "expected ADDRESS:PORT (e.g. 127.0.0.1:5005 or [::1]:5005)");
  const std::string host = text.substr(0, colon);
  const std::string port_text = text.substr(colon + 1);
  double port = 0;
  if (!parse_finite_double(port_text, port) || port != static_cast<int>(port) || port < 0 || port > 65535)
    bad_listen(text, fmt::format("port \"{}\": expected an integer from 0 to 65535", port_text));
  SocketAddress a;
  const bool v6 = host.size() >= 2 && host.front() == '[' && host.back() == ']';
  if (!parse_host(host, true, a))
    bad_listen(text, v6 ? fmt::format("\"{}\" is not an IPv6 literal", host.substr(1, host.size() - 2))
                        : fmt::format("\"{}\" is not an IPv4 literal (an IPv6 one goes in brackets: "
                                      "[::1]:5005)",
                                      host));
  if (a.storage.ss_family == AF_INET6)
    reinterpret_cast<sockaddr_in6*>(&a.storage)->sin6_port = htons(static_cast<std::uint16_t>(port));
  else
    reinterpret_cast<sockaddr_in*>(&a.storage)->sin_port = htons(static_cast<std::uint16_t>(port));
  return a;
}

const std::uint8_t* address_bytes(const sockaddr_storage& s) {
  return s.ss_family == AF_INET6
             ? reinterpret_cast<const std::uint8_t*>(&reinterpret_cast<const sockaddr_in6*>(&s)->sin6_addr)
             : reinterpret_cast<const std::uint8_t*>(&reinterpret_cast<const sockaddr_in*>(&s)->sin_addr);
}

std::uint16_t port_of(const sockaddr_storage& s) {
  return ntohs(s.ss_family == AF_INET6 ? reinterpret_cast<const sockaddr_in6*>(&s)->sin6_port
                                       : reinterpret_cast<const sockaddr_in*>(&s)->sin_port);
}

/// "ADDR[/PREFIX]", IPv4 or IPv6 (without brackets).
CosimServer::AllowedNet parse_allow(const std::string& text) {
  const std::size_t slash = text.find('/');
  SocketAddress a;
  const std::string host = text.substr(0, slash);
  if (!parse_host(host, false, a))
    throw_parameter("allow",
                    fmt::format("\"{}\": \"{}\" is not an IPv4 or IPv6 literal (expected ADDR[/PREFIX], "
                                "e.g. 192.0.2.20 or 192.0.2.0/24)",
                                text, host));
  CosimServer::AllowedNet net;
  net.family = a.storage.ss_family;
  const int bits = net.family == AF_INET6 ? 128 : 32;
  std::memcpy(net.bytes, address_bytes(a.storage), static_cast<std::size_t>(bits / 8));
  net.prefix = bits;
  if (slash != std::string::npos) {
    double prefix = -1;
    const std::string prefix_text = text.substr(slash + 1);
    if (!parse_finite_double(prefix_text, prefix) || prefix != std::floor(prefix) || prefix < 0 ||
        prefix > bits)
      throw_parameter("allow", fmt::format("\"{}\": prefix \"{}\": expected an integer from 0 to {}", text,
                                           prefix_text, bits));
    net.prefix = static_cast<int>(prefix);
  }
  return net;
}

bool in_net(const CosimServer::AllowedNet& net, const sockaddr_storage& s) {
  if (s.ss_family != net.family) return false;
  const std::uint8_t* b = address_bytes(s);
  for (int bit = 0; bit < net.prefix; ++bit) {
    const int byte = bit / 8, mask = 0x80 >> (bit % 8);
    if ((b[byte] & mask) != (net.bytes[byte] & mask)) return false;
  }
  return true;
}

bool is_loopback(const sockaddr_storage& s) {
  if (s.ss_family == AF_INET6)
    return IN6_IS_ADDR_LOOPBACK(&reinterpret_cast<const sockaddr_in6*>(&s)->sin6_addr);
  return address_bytes(s)[0] == 127;
}

/// ADDR:PORT into a fixed buffer (no allocation: the peers' statistics are filled while serving).
void format_address(const sockaddr_storage& s, std::array<char, 64>& out) {
  char host[INET6_ADDRSTRLEN] = {};
  inet_ntop(s.ss_family, address_bytes(s), host, sizeof host);
  std::snprintf(out.data(), out.size(), s.ss_family == AF_INET6 ? "[%s]:%u" : "%s:%u", host,
                static_cast<unsigned>(port_of(s)));
}

bool same_peer(const sockaddr_storage& a, const sockaddr_storage& b) {
  if (a.ss_family != b.ss_family || port_of(a) != port_of(b)) return false;
  return std::memcmp(address_bytes(a), address_bytes(b), a.ss_family == AF_INET6 ? 16 : 4) == 0;
}

double steady_s() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// The kernel's SO_TIMESTAMPNS stamp is CLOCK_REALTIME.
double realtime_s() {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

RtInput rt_input_of(const RequestDatagram& r) {
  return {r.t_s, r.input,
          (r.flags & request_flag_rod_position) ? RtInputKind::rod_position_m : RtInputKind::wheel_angle_deg,
          r.v_m_per_s};
}

ReplyDatagram reply_of(const RtOutput& out, std::uint32_t sequence) {
  ReplyDatagram reply;
  reply.status = static_cast<std::uint16_t>(out.status);
  reply.sequence = sequence;
  reply.force_N = out.force_N;
  reply.p_A_bar = out.p_A_bar;
  reply.p_B_bar = out.p_B_bar;
  reply.u_m = out.u_m;
  return reply;
}

void check_period(const char* name, double value_ms) {
  if (!(value_ms > 0 && value_ms <= CosimServerLimits::max_period_ms))
    throw_parameter(name, fmt::format("{}: expected a period in (0, {:.0f}] ms", value_ms,
                                      CosimServerLimits::max_period_ms));
}

}  // namespace

CosimServer::CosimServer(const std::function<std::unique_ptr<RtStep>()>& make_step,
                         const CosimServerOptions& options)
    : options_(options) {
  check_period("watchdog_ms", options.watchdog_ms);
  if (!options_.max_queue_ms) options_.max_queue_ms = options.watchdog_ms;
  check_period("max_queue_ms", *options_.max_queue_ms);
  if (options.duration_s &&
      !(*options.duration_s > 0 && *options.duration_s <= CosimServerLimits::max_duration_s))
    throw_parameter("duration_s", fmt::format("{}: expected a time in (0, {:g}] s", *options.duration_s,
                                              CosimServerLimits::max_duration_s));
  if (!(options.peer_idle_s > 0 && options.peer_idle_s <= CosimServerLimits::max_peer_idle_s))
    throw_parameter("peer_idle_s", fmt::format("{}: expected a time in (0, {:g}] s", options.peer_idle_s,
                                               CosimServerLimits::max_peer_idle_s));
  if (!(options.max_peers >= 1 && options.max_peers <= CosimServerLimits::max_peers))
    throw_parameter("max_peers", fmt::format("{}: expected an integer from 1 to {}", options.max_peers,
                                             CosimServerLimits::max_peers));
  SocketAddress address = parse_listen(options.listen);
  for (const std::string& text : options.allow) allow_.push_back(parse_allow(text));
  if (allow_.empty()) {
    // Anyone on a bench network could otherwise drive 200-bar hydraulics: an address other
    // than loopback serves only the hosts it names.
    if (!is_loopback(address.storage))
      throw_parameter("allow",
                      fmt::format("--listen {} is not a loopback address: name the hosts that may send "
                                  "with --allow ADDR[/PREFIX] (e.g. the cRIO's address)",
                                  options.listen));
    allow_.push_back(parse_allow("127.0.0.0/8"));
    allow_.push_back(parse_allow("::1"));
  }
  peers_.resize(options.max_peers);
  for (Peer& p : peers_) p.step = make_step();
  batch_.resize(batch_capacity);

  fd_ = ::socket(address.storage.ss_family, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0)
    throw Error(ExitCode::unavailable,
                fmt::format("{}: cannot open a UDP socket: {}", options.listen, std::strerror(errno)));
  if (address.storage.ss_family == AF_INET6) {
    const int only = 1;  // [::] serves IPv6 only: an IPv4 client names an IPv4 address
    ::setsockopt(fd_, IPPROTO_IPV6, IPV6_V6ONLY, &only, sizeof only);
  }
  // Room for a burst: the kernel caps this at net.core.rmem_max.
  const int buffer = 1 << 20;
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
  // The kernel's receive time of each datagram: how long it waited is what makes it late.
  const int stamp = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &stamp, sizeof stamp);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address.storage), address.length) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    throw Error(ExitCode::unavailable,
                fmt::format("{}: cannot listen: {}", options.listen, std::strerror(error)));
  }
  socklen_t length = sizeof address.storage;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&address.storage), &length);
  std::array<char, 64> text{};
  format_address(address.storage, text);
  local_address_ = text.data();
}

CosimServer::~CosimServer() {
  if (fd_ >= 0) ::close(fd_);
}

const RtStep& CosimServer::model() const { return *peers_.front().step; }

bool CosimServer::allowed(const sockaddr_storage& from) const {
  return std::any_of(allow_.begin(), allow_.end(), [&](const AllowedNet& net) { return in_net(net, from); });
}

CosimServer::Peer* CosimServer::find_peer(const sockaddr_storage& from) {
  for (Peer& p : peers_)
    if (p.active && same_peer(p.address, from)) return &p;
  return nullptr;
}

bool CosimServer::free_peer() const {
  return std::any_of(peers_.begin(), peers_.end(), [](const Peer& p) { return !p.active; });
}

CosimServer::Peer* CosimServer::new_peer(const sockaddr_storage& from, socklen_t length, double now_s) {
  for (Peer& p : peers_) {
    if (p.active) continue;
    // A new peer starts from rest, as a fresh server does.
    p.step->reset();
    p.active = true;
    p.address = sockaddr_storage{};
    std::memcpy(&p.address, &from, std::min<std::size_t>(length, sizeof p.address));
    p.live = p.fail_safe = p.trip_pending = p.have_sequence = false;
    p.last_sequence = 0;
    p.last_input_s = p.last_heard_s = now_s;
    p.stats = stats_.peers_seen < CosimStats::listed_peers ? &stats_.peers[stats_.peers_seen] : nullptr;
    if (p.stats) format_address(from, p.stats->address);
    ++stats_.peers_seen;
    return &p;
  }
  return nullptr;
}

/// The watchdog of each peer, and the peers gone idle.
void CosimServer::expire(double now_s) {
  const double watchdog_s = options_.watchdog_ms * 1e-3;
  for (Peer& p : peers_) {
    if (!p.active) continue;
    if (p.live && now_s - p.last_input_s >= watchdog_s) {
      p.live = false;
      p.fail_safe = p.trip_pending = true;
      p.have_sequence = false;  // a DAQ that restarted may count from 0 again
      p.step->reset();          // rates restart with the next input
    }
    if (now_s - p.last_heard_s >= options_.peer_idle_s) {
      p.active = false;
      if (p.stats) p.stats->forgotten = true;
    }
  }
}

void CosimServer::run(const std::atomic<bool>& stop, const sigset_t* wait_mask) {
  const double start = steady_s();
  const double watchdog_s = options_.watchdog_ms * 1e-3;
  const std::optional<double> end =
      options_.duration_s ? std::optional(start + *options_.duration_s) : std::nullopt;
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];

  while (!stop.load()) {
    const double now = steady_s();
    expire(now);
    if (end && now >= *end) {
      stats_.stopped_by = "duration";
      break;
    }
    // Wake for a watchdog's deadline, a peer's idle time, the end, or at least once a second.
    double wake = now + 1.0;
    for (const Peer& p : peers_) {
      if (!p.active) continue;
      if (p.live) wake = std::min(wake, p.last_input_s + watchdog_s);
      wake = std::min(wake, p.last_heard_s + options_.peer_idle_s);
    }
    if (end) wake = std::min(wake, *end);
    const double wait = std::max(wake - now, 0.0);
    const timespec timeout{static_cast<std::time_t>(wait),
                           static_cast<long>((wait - std::floor(wait)) * 1e9)};
    pollfd pfd{fd_, POLLIN, 0};
    const int ready = ::ppoll(&pfd, 1, &timeout, wait_mask);
    if (ready <= 0) continue;  // timeout or a signal (EINTR): the loop's checks decide
    // Drain what has arrived, then answer it: a backlog is seen whole, so that after a stall
    // only each peer's newest request is integrated.
    std::size_t count = 0;
    bool limit = false;
    while (count < batch_.size()) {
      Received& r = batch_[count];
      iovec io{r.bytes, sizeof r.bytes};
      msghdr message{};
      message.msg_name = &r.from;
      message.msg_namelen = sizeof r.from;
      message.msg_iov = &io;
      message.msg_iovlen = 1;
      message.msg_control = control;
      message.msg_controllen = sizeof control;
      const ssize_t n = ::recvmsg(fd_, &message, MSG_DONTWAIT | MSG_TRUNC);
      if (n < 0) break;  // EAGAIN: drained (any other error: the next poll tells)
      r.received_s = steady_s();
      r.from_length = message.msg_namelen;
      r.size = static_cast<std::size_t>(n);  // MSG_TRUNC: the real length, so an oversized one shows
      r.queued_s = 0.0;
      for (cmsghdr* c = CMSG_FIRSTHDR(&message); c; c = CMSG_NXTHDR(&message, c)) {
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
          timespec stamp{};
          std::memcpy(&stamp, CMSG_DATA(c), sizeof stamp);
          const double stamp_s =
              static_cast<double>(stamp.tv_sec) + 1e-9 * static_cast<double>(stamp.tv_nsec);
          r.queued_s = std::max(realtime_s() - stamp_s, 0.0);
        }
      }
      ++count;
      if (options_.max_datagrams && stats_.datagrams_in + count >= *options_.max_datagrams) {
        limit = true;
        break;
      }
    }
    serve_batch(count);
    if (limit) {
      stats_.stopped_by = "max_datagrams";
      stats_.run_s = steady_s() - start;
      return;
    }
  }
  if (stats_.stopped_by.empty()) stats_.stopped_by = "signal";
  stats_.run_s = steady_s() - start;
}

void CosimServer::serve_batch(std::size_t count) {
  const double max_queue_s = *options_.max_queue_ms * 1e-3;
  for (Peer& p : peers_) {
    p.stalled = false;
    p.newest = nullptr;
  }
  // Who sent it, whether it is readable, whether it waited too long.
  for (std::size_t i = 0; i < count; ++i) {
    Received& r = batch_[i];
    ++stats_.datagrams_in;
    r.peer = nullptr;
    r.late = r.superseded = false;
    const RequestCheck check =
        decode_request(std::span<const std::uint8_t>(r.bytes, std::min(r.size, sizeof r.bytes)), r.request);
    r.check = r.size > request_datagram_size ? RequestCheck::wrong_size : check;
    if (!allowed(r.from)) {
      ++stats_.not_allowed;
      r.size = 0;  // unanswered
      continue;
    }
    ++stats_.by_check[static_cast<std::size_t>(r.check)];
    if (!answered(r.check)) continue;
    expire(r.received_s);
    r.peer = find_peer(r.from);
    // A peer begins with its first valid request; an unreadable one from a new source is
    // answered (0x41) without one, unless every peer is taken.
    if (!r.peer && (r.check == RequestCheck::ok || !free_peer())) {
      r.peer = r.check == RequestCheck::ok ? new_peer(r.from, r.from_length, r.received_s) : nullptr;
      if (!r.peer) {
        ++stats_.beyond_max_peers;
        r.size = 0;  // unanswered
        continue;
      }
    }
    if (r.peer) {
      r.peer->last_heard_s = r.received_s;
      if (r.peer->stats) ++r.peer->stats->datagrams_in;
    }
    r.late = r.queued_s > max_queue_s;
    if (r.late && r.peer) r.peer->stalled = true;
  }
  // After a stall (a late request in the backlog), only each peer's newest fresh request is
  // integrated: the others would replay a manoeuvre the bench has already left.
  for (std::size_t i = 0; i < count; ++i) {
    Received& r = batch_[i];
    if (!r.peer || !r.peer->stalled || r.late || r.check != RequestCheck::ok) continue;
    Received*& newest = r.peer->newest;
    if (!newest) {
      newest = &r;
    } else if (serial_after(r.request.sequence, newest->request.sequence)) {
      newest->superseded = true;
      newest = &r;
    } else {
      r.superseded = true;
    }
  }
  std::uint8_t out[reply_datagram_size];
  for (std::size_t i = 0; i < count; ++i) {
    Received& r = batch_[i];
    if (r.size == 0 || !answered(r.check)) continue;
    Peer* peer = r.peer;
    CosimPeerStats* ps = peer ? peer->stats : nullptr;
    RtOutput result;
    double compute_s = 0.0;
    const RtInput input = rt_input_of(r.request);
    const RtStep* step = peer ? peer->step.get() : nullptr;
    if (peer) expire(r.received_s);
    if (r.check != RequestCheck::ok || !step ||
        !step->accepts(input)) {  // an input error, whatever its sequence
      result = rt_fail_safe_output(rt_status::input_error | rt_status::not_integrated);
      if (r.check == RequestCheck::ok) ++stats_.out_of_range;
      if (ps) ++ps->input_errors;
    } else if (r.late) {
      result = rt_fail_safe_output(rt_status::late | rt_status::not_integrated);
      ++stats_.late;
      if (ps) ++ps->late;
    } else if (r.superseded) {
      result = rt_fail_safe_output(rt_status::not_integrated);
      ++stats_.superseded;
      if (ps) ++ps->superseded;
    } else if (peer->have_sequence && !serial_after(r.request.sequence, peer->last_sequence)) {
      result = peer->step->last();  // stale or duplicate: the current outputs, not integrated
      result.status |= rt_status::not_integrated;
      ++stats_.stale;
      if (ps) ++ps->stale;
    } else {
      try {
        const double t0 = steady_s();
        result = peer->step->step(input);
        compute_s = steady_s() - t0;
        stats_.compute.record(compute_s);
      } catch (...) {  // a bug: answered with the fail-safe, counted
        ++stats_.internal_errors;
        result = rt_fail_safe_output(rt_status::input_error | rt_status::not_integrated);
      }
      if (result.status & rt_status::input_error) {
        ++stats_.internal_errors;  // accepts() said otherwise: a bug
      } else if (result.status & rt_status::not_integrated) {
        ++stats_.stale;  // time did not increase
        if (ps) ++ps->stale;
      } else {
        ++stats_.integrated;
        if (ps) ++ps->integrated;
        peer->have_sequence = true;
        peer->last_sequence = r.request.sequence;
        peer->last_input_s = r.received_s;
        peer->live = true;
        if (peer->fail_safe) result.status |= rt_status::watchdog_fail_safe;  // the sample that resumes
        peer->fail_safe = false;
      }
    }
    if (peer && peer->fail_safe) {
      result.status |= rt_status::watchdog_fail_safe;
      result.p_A_bar = result.p_B_bar = 0.0;
    }
    if (peer && peer->trip_pending && (result.status & rt_status::watchdog_fail_safe)) {
      peer->trip_pending = false;  // a trip that a reply carries
      ++stats_.watchdog_trips;
      if (ps) ++ps->watchdog_trips;
    }
    ReplyDatagram reply = reply_of(result, r.request.sequence);
    reply.compute_us = compute_s * 1e6;
    encode_reply(reply, out);
    if (::sendto(fd_, out, sizeof out, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&r.from),
                 r.from_length) == static_cast<ssize_t>(sizeof out)) {
      ++stats_.datagrams_out;
      if (ps) ++ps->datagrams_out;
    } else {
      ++stats_.send_errors;
    }
    const double sent = steady_s();
    stats_.receive_to_send.record(sent - r.received_s);
    stats_.queue.record(r.queued_s + (sent - r.received_s));
  }
}

}  // namespace dutycycle
