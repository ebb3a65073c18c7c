// dutycycle-rt: the co-simulation server (model.md §12). One UDP request datagram in, one reply
// out, on the same step as the C library and dutycycle-gen --stream. A thin layer over the
// library: options, signals, the statistics file.
#include <pthread.h>

#include <atomic>
#include <charconv>
#include <csignal>
#include <cstdint>
#include <memory>
#include <ostream>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/output_file.hpp"
#include "dutycycle/io/text_input.hpp"
#include "dutycycle/rt/cosim_server.hpp"
#include "dutycycle/usecases/model_options.hpp"
#include "dutycycle_apps/cli_support.hpp"
#include "dutycycle_apps/tools.hpp"

namespace dutycycle::apps {
// The tool's options and help text, in a namespace of their own so that the tools' files can
// be compiled together (CMAKE_UNITY_BUILD).
namespace dutycycle_rt_cli {

constexpr const char* description =
    "Co-simulation server for the bench's DAQ (share/doc/model.md section 12, share/doc/cosim.md):\n"
    "each UDP request datagram (40 bytes, big-endian: magic \"DCRT\", layout 1, flags, sequence,\n"
    "t_s, steering-wheel angle in deg or rod position in m, vehicle speed) advances the duty-cycle\n"
    "chain by one sample, and is answered to its sender with one reply datagram (56 bytes: status\n"
    "bits, echoed sequence, force, set-points of valves A and B in bar, rod position, the model's\n"
    "time). Rates by backward difference, as dutycycle-gen --stream. A sequence number not above\n"
    "the last integrated one is answered but not integrated; a datagram of the wrong size, magic\n"
    "or version gets no reply; a readable one with a bad field gets the input-error bit and 0 bar.\n"
    "No input for --watchdog-ms: both set-points 0 bar, flagged, until input resumes.\n"
    "Each peer (source address and port) has a model state of its own (at most --max-peers,\n"
    "forgotten after --peer-idle-s without a datagram); only sources in --allow are served\n"
    "(default: loopback, and only when listening on loopback). A request that waited in the\n"
    "queue longer than --max-queue-ms gets status 0x80 and 0 bar, not integrated; after such a\n"
    "stall only each peer's newest request is integrated. Sequence numbers wrap (RFC 1982).\n"
    "Ends on SIGINT, SIGTERM, SIGHUP, SIGQUIT or SIGUSR1, after --duration-s or\n"
    "--max-datagrams, with the statistics on stderr (and --stats FILE as JSON).\n\n"
    "Exit status: 0 ok, 64 usage, 65 bad data, 66 unreadable input, 69 cannot listen,\n"
    "73 cannot create the statistics file, 74 write error, 70 internal error.";

struct Options {
  std::string soil, tractor = "t4-75-4rm", bench = "paper-platform";
  ModelOptionValues model;  ///< the options table's (usecases/model_options.hpp), as given
  CosimServerOptions server;
  std::string max_datagrams;
  std::string max_peers;
  std::string stats;
};

void add_options(CLI::App& app, Options& o) {
  app.add_option("--listen", o.server.listen,
                 "Address to listen on: an IPv4 literal with port, or [IPv6]:port (port 0: any free one)")
      ->capture_default_str();
  add_number_option(app, "--watchdog-ms", o.server.watchdog_ms,
                    "No input for this long sets both set-points to 0 bar until input resumes, ms");
  add_number_option(app, "--max-queue-ms", o.server.max_queue_ms,
                    "A request older than this when its turn comes (kernel receive time stamp) gets 0 bar "
                    "and status 0x80, not integrated, ms (default: the watchdog's period)");
  add_number_option(app, "--peer-idle-s", o.server.peer_idle_s,
                    "A peer (address and port) without a datagram for this long is forgotten, s");
  app.add_option("--max-peers", o.max_peers,
                 "Peers served at once, each with its own model state (1 to 64; default 4); a datagram "
                 "from one more is counted and not answered");
  app.add_option("--allow", o.server.allow,
                 "ADDR[/PREFIX] that may send (repeatable); default: loopback, only when --listen is a "
                 "loopback address (another --listen needs --allow)");
  add_number_option(app, "--duration-s", o.server.duration_s, "Stop by itself after this long, s");
  app.add_option("--max-datagrams", o.max_datagrams, "Stop by itself after this many datagrams");
  app.add_option("--stats", o.stats, "Write the statistics as JSON to FILE on exit (atomically)");
  app.add_option("--soil", o.soil,
                 "Soil catalog, to compute the contact directly (file or id; default fertile-loam)");
  app.add_option("--tractor", o.tractor, "Tractor catalog (linkage, and the contact's tractor)")
      ->capture_default_str();
  app.add_option("--bench", o.bench, "Bench catalog (steering unit, cylinders, pressure limit)")
      ->capture_default_str();
  // The model's options: the library's table, the same names and ranges as dc_rt_create's
  // options JSON (share/doc/cosim.md).
  for (const ModelOption& option : model_options()) {
    const std::string flag(option.flag), key(option.key);
    const std::string help = fmt::format("{} ({}; default: {}; options JSON: \"{}\")", option.meaning,
                                         option.range, option.default_value, option.key);
    if (option.type == OptionType::number)
      add_number_option(app, flag, *o.model.number(key), help);
    else
      app.add_option_function<std::string>(
          flag, [&o, key](const std::string& text) { *o.model.text(key) = text; }, help);
  }
}

/// An integer option from 1 to `max`.
std::uint64_t count_option(const char* flag, const std::string& text, std::uint64_t max) {
  std::uint64_t n = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, n);
  if (ec != std::errc() || ptr != end || n == 0 || n > max)
    throw_usage(fmt::format("{} \"{}\": expected an integer from 1 to {}", flag, bounded_excerpt(text), max));
  return n;
}

DutyCycleRequest request_of(Options& o) {
  if (!o.max_datagrams.empty())
    o.server.max_datagrams = count_option("--max-datagrams", o.max_datagrams, UINT64_MAX);
  if (!o.max_peers.empty())
    o.server.max_peers = count_option("--max-peers", o.max_peers, CosimServerLimits::max_peers);
  return stream_request(o.model, o.soil, o.tractor, o.bench, OptionDoor::command_line);
}

std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) { stop_requested.store(true); }

/// The signals that end the run cleanly, with the statistics and no temporary file left: an
/// operator's Ctrl-C or Ctrl-Backslash, a service manager's SIGTERM, a closed terminal's SIGHUP, a
/// script's SIGUSR1. Blocked except while the server waits for a datagram (so none is missed
/// between its checks), restored afterwards.
constexpr int stop_signals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1};
constexpr std::size_t stop_signal_count = sizeof stop_signals / sizeof stop_signals[0];

class StopSignals {
 public:
  StopSignals() {
    stop_requested.store(false);
    struct sigaction action {};
    action.sa_handler = request_stop;
    sigemptyset(&action.sa_mask);
    sigset_t block;
    sigemptyset(&block);
    for (std::size_t i = 0; i < stop_signal_count; ++i) {
      sigaction(stop_signals[i], &action, &old_[i]);
      sigaddset(&block, stop_signals[i]);
    }
    pthread_sigmask(SIG_BLOCK, &block, &old_mask_);
    wait_mask_ = old_mask_;
    for (const int signal : stop_signals) sigdelset(&wait_mask_, signal);
  }
  ~StopSignals() {
    pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
    for (std::size_t i = 0; i < stop_signal_count; ++i) sigaction(stop_signals[i], &old_[i], nullptr);
  }
  const sigset_t* wait_mask() const { return &wait_mask_; }

 private:
  struct sigaction old_[stop_signal_count] {};
  sigset_t old_mask_{}, wait_mask_{};
};

}  // namespace dutycycle_rt_cli

int dutycycle_rt(const std::vector<std::string>& args, std::istream& /*in*/, std::ostream& out,
                 std::ostream& err) {
  using namespace dutycycle_rt_cli;
  CLI::App app(description, "dutycycle-rt");
  Options o;
  add_options(app, o);
  if (!parse_command_line(app, args, out)) return 0;
  const DutyCycleRequest request = request_of(o);
  // The statistics file is created (as a temporary) before serving: a bad path fails now.
  std::unique_ptr<AtomicOutputFile> stats_file;
  if (!o.stats.empty()) stats_file = std::make_unique<AtomicOutputFile>(o.stats);
  // The signals are caught from here on: a stop while the peers' model states are made still
  // leaves the statistics and no temporary.
  const StopSignals signals;
  CosimServer server([&request] { return std::make_unique<RtStep>(request); }, o.server);
  err << fmt::format("dutycycle-rt: listening on {} (watchdog {} ms)\n", server.local_address(),
                     o.server.watchdog_ms)
      << std::flush;
  server.run(stop_requested, signals.wait_mask());
  err << "dutycycle-rt: " << cosim_stats_summary(server.stats()) << '\n' << std::flush;
  if (stats_file) {
    stats_file->write(cosim_stats_json(server.stats(), server.local_address(), server.options(),
                                       server.model().run().provenance())
                          .dump(2) +
                      "\n");
    stats_file->commit();
  }
  return 0;
}

}  // namespace dutycycle::apps
