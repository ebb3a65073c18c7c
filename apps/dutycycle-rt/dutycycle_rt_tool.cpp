// dutycycle-rt: the co-simulation server (model.md §12). One UDP request datagram in, one reply
// out, on the same step as the C library and dutycycle-gen --stream. A thin layer over the
// library: options, signals, the statistics file.
#include <pthread.h>

#include <atomic>
#include <charconv>
#include <csignal>
#include <memory>
#include <ostream>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/output_file.hpp"
#include "dutycycle/io/text_input.hpp"
#include "dutycycle/rt/cosim_server.hpp"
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
    "Ends on SIGINT or SIGTERM, after --duration-s or --max-datagrams, with the statistics on\n"
    "stderr (and --stats FILE as JSON).\n\n"
    "Exit status: 0 ok, 64 usage, 65 bad data, 66 unreadable input, 69 cannot listen,\n"
    "73 cannot create the statistics file, 74 write error, 70 internal error.";

struct Options {
  DutyCycleRequest request;
  std::string contact;
  ContactCliOptions contact_options;
  CosimServerOptions server;
  std::string max_datagrams;
  std::string stats;
};

void add_options(CLI::App& app, Options& o) {
  DutyCycleRequest& r = o.request;
  app.add_option("--listen", o.server.listen,
                 "Address to listen on: an IPv4 literal with port, or [IPv6]:port (port 0: any free one)")
      ->capture_default_str();
  add_number_option(app, "--watchdog-ms", o.server.watchdog_ms,
                    "No input for this long sets both set-points to 0 bar until input resumes, ms");
  add_number_option(app, "--duration-s", o.server.duration_s, "Stop by itself after this long, s");
  app.add_option("--max-datagrams", o.max_datagrams, "Stop by itself after this many datagrams");
  app.add_option("--stats", o.stats, "Write the statistics as JSON to FILE on exit (atomically)");
  app.add_option("--contact", o.contact, "soil-sinkage JSON result (a file), instead of --soil");
  app.add_option("--soil", r.soil,
                 "Soil catalog, to compute the contact directly (file or id; default fertile-loam)");
  app.add_option("--tractor", r.tractor, "Tractor catalog (linkage, and the contact's tractor)")
      ->capture_default_str();
  app.add_option("--bench", r.bench, "Bench catalog (steering unit, cylinders, pressure limit)")
      ->capture_default_str();
  add_contact_options(app, o.contact_options, true);
  add_number_option(app, "--omega-eps-deg-per-s", r.omega_eps_deg_per_s,
                    "Hub rate that regularises the direction sign tanh(gamma_dot/omega_eps), deg/s");
}

DutyCycleRequest request_of(const CLI::App& app, Options& o) {
  DutyCycleRequest r = o.request;
  r.stream = true;
  if (!o.contact.empty() && !r.soil.empty()) throw_usage("give either --contact FILE or --soil, not both");
  if (!o.contact.empty() && (app.count("--model") || app.count("--wheel") || app.count("--wheel-load") ||
                             app.count("--wheel-load-fraction") || app.count("--sinkage")))
    throw_usage(
        "--model, --wheel, --wheel-load(-fraction) and --sinkage define the contact; with "
        "--contact they were already applied by soil-sinkage");
  if (!(r.omega_eps_deg_per_s > 0))
    throw_usage(fmt::format("--omega-eps-deg-per-s {}: expected a positive value", r.omega_eps_deg_per_s));
  r.contact_options = contact_case_options(o.contact_options);
  if (o.contact_options.model == "transient") r.transient = TransientRequest{};  // the step's V drives it
  if (!o.contact.empty())
    r.contact = ContactDocumentText{read_file_bytes(o.contact), o.contact};
  else if (r.soil.empty())
    r.soil = "fertile-loam";
  if (!o.max_datagrams.empty()) {
    std::uint64_t n = 0;
    const char* end = o.max_datagrams.data() + o.max_datagrams.size();
    const auto [ptr, ec] = std::from_chars(o.max_datagrams.data(), end, n);
    if (ec != std::errc() || ptr != end || n == 0)
      throw_usage(fmt::format("--max-datagrams \"{}\": expected a positive integer", o.max_datagrams));
    o.server.max_datagrams = n;
  }
  return r;
}

std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) { stop_requested.store(true); }

/// SIGINT and SIGTERM end the run cleanly: blocked except while the server waits for a
/// datagram (so none is missed between its checks), restored afterwards.
class StopSignals {
 public:
  StopSignals() {
    stop_requested.store(false);
    struct sigaction action {};
    action.sa_handler = request_stop;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
    sigset_t block;
    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &block, &old_mask_);
    wait_mask_ = old_mask_;
    sigdelset(&wait_mask_, SIGINT);
    sigdelset(&wait_mask_, SIGTERM);
  }
  ~StopSignals() {
    pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  const sigset_t* wait_mask() const { return &wait_mask_; }

 private:
  struct sigaction old_int_ {
  }, old_term_{};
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
  RtStep step(request_of(app, o));
  // The statistics file is created (as a temporary) before serving: a bad path fails now.
  std::unique_ptr<AtomicOutputFile> stats_file;
  if (!o.stats.empty()) stats_file = std::make_unique<AtomicOutputFile>(o.stats);
  CosimServer server(step, o.server);
  err << fmt::format("dutycycle-rt: listening on {} (watchdog {} ms)\n", server.local_address(),
                     o.server.watchdog_ms)
      << std::flush;
  {
    const StopSignals signals;
    server.run(stop_requested, signals.wait_mask());
  }
  err << "dutycycle-rt: " << cosim_stats_summary(server.stats()) << '\n' << std::flush;
  if (stats_file) {
    stats_file->write(cosim_stats_json(server.stats(), server.local_address(), o.server.watchdog_ms,
                                       step.run().provenance())
                          .dump(2) +
                      "\n");
    stats_file->commit();
  }
  return 0;
}

}  // namespace dutycycle::apps
