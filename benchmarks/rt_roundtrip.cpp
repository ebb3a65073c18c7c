// Round-trip latency through dutycycle-rt on the loopback interface at the DAQ's pace: one
// request datagram every period on an absolute schedule (clock_nanosleep), the reply awaited
// before the next; prints the percentiles, the losses and the order as one JSON object.
// Usage: rt_roundtrip ADDRESS PORT SECONDS [RATE_HZ]   (run by benchmarks/run_benchmarks.py)
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>
#include <vector>

#include "dutycycle/rt/datagram.hpp"

namespace {
double now_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace dutycycle;
  if (argc < 4) {
    std::fprintf(stderr, "usage: rt_roundtrip ADDRESS PORT SECONDS [RATE_HZ]\n");
    return 64;
  }
  const double seconds = std::atof(argv[3]), rate = argc > 4 ? std::atof(argv[4]) : 1000.0;
  sockaddr_in server{};
  server.sin_family = AF_INET;
  server.sin_port = htons(static_cast<std::uint16_t>(std::atoi(argv[2])));
  if (inet_pton(AF_INET, argv[1], &server.sin_addr) != 1) return 64;
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0 || connect(fd, reinterpret_cast<const sockaddr*>(&server), sizeof server) != 0) return 69;
  const long n = std::lround(seconds * rate);
  const long period_ns = std::lround(1e9 / rate);
  std::vector<double> round_trip_us;
  round_trip_us.reserve(static_cast<std::size_t>(n));
  long lost = 0, out_of_order = 0, not_integrated = 0;
  timespec due{};
  clock_gettime(CLOCK_MONOTONIC, &due);
  for (long i = 0; i < n; ++i) {
    due.tv_nsec += period_ns;
    while (due.tv_nsec >= 1000000000L) {
      due.tv_nsec -= 1000000000L;
      ++due.tv_sec;
    }
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &due, nullptr);
    RequestDatagram request;
    request.sequence = static_cast<std::uint32_t>(i + 1);
    request.t_s = static_cast<double>(i) / rate;
    request.input = 600.0 * std::sin(2 * std::numbers::pi * static_cast<double>(i) / 4000.0);
    std::uint8_t bytes[request_datagram_size], reply_bytes[512];
    encode_request(request, bytes);
    const double sent = now_s();
    send(fd, bytes, sizeof bytes, 0);
    pollfd pfd{fd, POLLIN, 0};
    bool got = false;
    while (!got && poll(&pfd, 1, 100) > 0) {  // a reply later than 100 ms is lost
      const ssize_t size = recv(fd, reply_bytes, sizeof reply_bytes, 0);
      ReplyDatagram reply;
      if (size > 0 && decode_reply({reply_bytes, static_cast<std::size_t>(size)}, reply)) {
        if (reply.sequence != request.sequence) {
          ++out_of_order;
          continue;
        }
        round_trip_us.push_back((now_s() - sent) * 1e6);
        if (reply.status & 0x1) ++not_integrated;
        got = true;
      }
    }
    if (!got) ++lost;
  }
  std::sort(round_trip_us.begin(), round_trip_us.end());
  const auto at = [&](double q) {
    if (round_trip_us.empty()) return 0.0;
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(round_trip_us.size())));
    return round_trip_us[std::max<std::size_t>(rank, 1) - 1];
  };
  std::printf(
      "{\"sent\": %ld, \"answered\": %zu, \"lost\": %ld, \"out_of_order\": %ld, \"not_integrated\": %ld, "
      "\"p50_us\": %.2f, \"p99_us\": %.2f, \"p99_9_us\": %.2f, \"max_us\": %.2f}\n",
      n, round_trip_us.size(), lost, out_of_order, not_integrated, at(0.5), at(0.99), at(0.999),
      round_trip_us.empty() ? 0.0 : round_trip_us.back());
  close(fd);
  return 0;
}
