#include "dutycycle/rt/cosim_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/csv_reader.hpp"
#include "dutycycle/rt/rt_status.hpp"

namespace dutycycle {
namespace {

using Clock = std::chrono::steady_clock;

struct SocketAddress {
  sockaddr_storage storage{};
  socklen_t length = 0;
};

[[noreturn]] void bad_listen(const std::string& text, const std::string& why) {
  throw_parameter("listen", fmt::format("\"{}\": {}", text, why));
}

/// "A.B.C.D:PORT" or "[IPv6]:PORT": literals only, never a name to resolve.
SocketAddress parse_listen(const std::string& text) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos)
    bad_listen(text, "expected ADDRESS:PORT (e.g. 127.0.0.1:5005 or [::1]:5005)");
  std::string host = text.substr(0, colon);
  const std::string port_text = text.substr(colon + 1);
  double port = 0;
  if (!parse_finite_double(port_text, port) || port != static_cast<int>(port) || port < 0 || port > 65535)
    bad_listen(text, fmt::format("port \"{}\": expected an integer from 0 to 65535", port_text));
  SocketAddress a;
  const bool v6 = host.size() >= 2 && host.front() == '[' && host.back() == ']';
  if (v6) {
    host = host.substr(1, host.size() - 2);
    auto* in6 = reinterpret_cast<sockaddr_in6*>(&a.storage);
    in6->sin6_family = AF_INET6;
    in6->sin6_port = htons(static_cast<std::uint16_t>(port));
    if (inet_pton(AF_INET6, host.c_str(), &in6->sin6_addr) != 1)
      bad_listen(text, fmt::format("\"{}\" is not an IPv6 literal", host));
    a.length = sizeof(sockaddr_in6);
  } else {
    auto* in4 = reinterpret_cast<sockaddr_in*>(&a.storage);
    in4->sin_family = AF_INET;
    in4->sin_port = htons(static_cast<std::uint16_t>(port));
    if (inet_pton(AF_INET, host.c_str(), &in4->sin_addr) != 1)
      bad_listen(text, fmt::format("\"{}\" is not an IPv4 literal (an IPv6 one goes in brackets: [::1]:5005)",
                                   host));
    a.length = sizeof(sockaddr_in);
  }
  return a;
}

std::string to_string(const sockaddr_storage& s) {
  char host[INET6_ADDRSTRLEN] = {};
  if (s.ss_family == AF_INET6) {
    const auto* in6 = reinterpret_cast<const sockaddr_in6*>(&s);
    inet_ntop(AF_INET6, &in6->sin6_addr, host, sizeof host);
    return fmt::format("[{}]:{}", host, ntohs(in6->sin6_port));
  }
  const auto* in4 = reinterpret_cast<const sockaddr_in*>(&s);
  inet_ntop(AF_INET, &in4->sin_addr, host, sizeof host);
  return fmt::format("{}:{}", host, ntohs(in4->sin_port));
}

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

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

}  // namespace

CosimServer::CosimServer(RtStep& step, const CosimServerOptions& options) : step_(step), options_(options) {
  if (!(options.watchdog_ms > 0 && options.watchdog_ms <= 3.6e6))
    throw_parameter("watchdog_ms",
                    fmt::format("{}: expected a period in (0, 3600000] ms", options.watchdog_ms));
  if (options.duration_s && !(*options.duration_s > 0 && *options.duration_s <= 1e9))
    throw_parameter("duration_s", fmt::format("{}: expected a positive time in s", *options.duration_s));
  SocketAddress address = parse_listen(options.listen);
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
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address.storage), address.length) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    throw Error(ExitCode::unavailable,
                fmt::format("{}: cannot listen: {}", options.listen, std::strerror(error)));
  }
  socklen_t length = sizeof address.storage;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&address.storage), &length);
  local_address_ = to_string(address.storage);
}

CosimServer::~CosimServer() {
  if (fd_ >= 0) ::close(fd_);
}

void CosimServer::run(const std::atomic<bool>& stop, const sigset_t* wait_mask) {
  const Clock::time_point start = Clock::now();
  const auto watchdog = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double, std::milli>(options_.watchdog_ms));
  const std::optional<Clock::time_point> end =
      options_.duration_s ? std::optional(start + std::chrono::duration_cast<Clock::duration>(
                                                      std::chrono::duration<double>(*options_.duration_s)))
                          : std::nullopt;
  // Input is live from the first integrated datagram until the watchdog finds none for its
  // period; then the fail-safe holds until the next one integrates (model.md §12).
  bool live = false, fail_safe = false, have_sequence = false;
  std::uint32_t last_sequence = 0;
  Clock::time_point last_input = start;
  std::uint8_t in[request_datagram_size + 1];  // one byte more, so that an oversized datagram shows
  std::uint8_t out[reply_datagram_size];

  const auto check_watchdog = [&](Clock::time_point now) {
    if (live && now - last_input >= watchdog) {
      ++stats_.watchdog_trips;
      live = false;
      fail_safe = true;
      have_sequence = false;  // a DAQ that restarted may count from 0 again
      step_.reset();          // rates restart with the next input
    }
  };

  while (!stop.load()) {
    Clock::time_point now = Clock::now();
    check_watchdog(now);
    if (end && now >= *end) {
      stats_.stopped_by = "duration";
      break;
    }
    // Wake for the watchdog's deadline, the end, or at least once a second.
    Clock::time_point wake = now + std::chrono::seconds(1);
    if (live) wake = std::min(wake, last_input + watchdog);
    if (end) wake = std::min(wake, *end);
    const auto wait =
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::max(wake - now, Clock::duration{}));
    const timespec timeout{static_cast<std::time_t>(wait.count() / 1000000000),
                           static_cast<long>(wait.count() % 1000000000)};
    pollfd pfd{fd_, POLLIN, 0};
    const int ready = ::ppoll(&pfd, 1, &timeout, wait_mask);
    if (ready <= 0) continue;  // timeout or a signal (EINTR): the loop's checks decide
    // Drain what has arrived, each datagram answered before the next is read.
    for (;;) {
      sockaddr_storage from{};
      socklen_t from_length = sizeof from;
      const ssize_t n = ::recvfrom(fd_, in, sizeof in, MSG_DONTWAIT | MSG_TRUNC,
                                   reinterpret_cast<sockaddr*>(&from), &from_length);
      if (n < 0) break;  // EAGAIN: drained (any other error: the next poll tells)
      const Clock::time_point received = Clock::now();
      check_watchdog(received);
      ++stats_.datagrams_in;
      RequestDatagram request;
      const RequestCheck check = decode_request(
          std::span<const std::uint8_t>(in, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof in)),
          request);
      // MSG_TRUNC returns the real length: a datagram longer than the buffer is still wrong_size.
      const RequestCheck verdict =
          static_cast<std::size_t>(n) > request_datagram_size ? RequestCheck::wrong_size : check;
      ++stats_.by_check[static_cast<std::size_t>(verdict)];
      if (answered(verdict)) {
        RtOutput result;
        double compute_s = 0.0;
        const RtInput input = rt_input_of(request);
        if (verdict != RequestCheck::ok || !step_.accepts(input)) {  // an input error, whatever its sequence
          result = rt_fail_safe_output(rt_status::input_error | rt_status::not_integrated);
          if (verdict == RequestCheck::ok) ++stats_.out_of_range;
        } else if (have_sequence && request.sequence <= last_sequence) {
          result = step_.last();  // stale or duplicate: the current outputs, not integrated
          result.status |= rt_status::not_integrated;
          ++stats_.stale;
        } else {
          try {
            const Clock::time_point t0 = Clock::now();
            result = step_.step(input);
            compute_s = seconds(Clock::now() - t0);
            stats_.compute.record(compute_s);
          } catch (...) {  // a bug: answered with the fail-safe, counted
            ++stats_.internal_errors;
            result = rt_fail_safe_output(rt_status::input_error | rt_status::not_integrated);
          }
          if (result.status & rt_status::input_error) {
            ++stats_.internal_errors;  // accepts() said otherwise: a bug
          } else if (result.status & rt_status::not_integrated) {
            ++stats_.stale;  // time did not increase
          } else {
            ++stats_.integrated;
            have_sequence = true;
            last_sequence = request.sequence;
            last_input = received;
            live = true;
            if (fail_safe) result.status |= rt_status::watchdog_fail_safe;  // the sample that resumes
            fail_safe = false;
          }
        }
        if (fail_safe) {
          result.status |= rt_status::watchdog_fail_safe;
          result.p_A_bar = result.p_B_bar = 0.0;
        }
        ReplyDatagram reply = reply_of(result, request.sequence);
        reply.compute_us = compute_s * 1e6;
        encode_reply(reply, out);
        if (::sendto(fd_, out, sizeof out, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&from),
                     from_length) == static_cast<ssize_t>(sizeof out))
          ++stats_.datagrams_out;
        else
          ++stats_.send_errors;
        stats_.receive_to_send.record(seconds(Clock::now() - received));
      }
      if (options_.max_datagrams && stats_.datagrams_in >= *options_.max_datagrams) {
        stats_.stopped_by = "max_datagrams";
        stats_.run_s = seconds(Clock::now() - start);
        return;
      }
    }
  }
  if (stats_.stopped_by.empty()) stats_.stopped_by = "signal";
  stats_.run_s = seconds(Clock::now() - start);
}

}  // namespace dutycycle
