// dutycycle-gen: the duty cycle of the steering cylinder, sample by sample, for a steering
// manoeuvre (model.md §0, §6, §7). A thin layer over the library.
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <optional>
#include <ostream>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/text_input.hpp"
#include "dutycycle/usecases/duty_cycle_run.hpp"
#include "dutycycle/usecases/model_options.hpp"
#include "dutycycle_apps/cli_support.hpp"
#include "dutycycle_apps/tools.hpp"

namespace dutycycle::apps {
// The tool's options and help text, in a namespace of their own so that the tools' files can
// be compiled together (CMAKE_UNITY_BUILD).
namespace dutycycle_gen_cli {

constexpr const char* description =
    "Duty cycle of the steering cylinder for a steering manoeuvre: at every sample the steering-\n"
    "wheel angle becomes the rod position (clamped at the end stops), the hub angles and rates, the\n"
    "hub torque per wheel from the contact model, the actuator force, and the load generator's\n"
    "set-point, active valve and limit flags (share/doc/model.md sections 0, 6, 7). Any axle of the\n"
    "library (section 13, the tractor's steering_linkage.type): for a trapezoid u is the cylinder's\n"
    "travel toward steering right (the twins' mean), the stops are the locks, and the steering\n"
    "wheel meters its oil into the chambers that grow (a differential cylinder's bore one way, its\n"
    "annulus the other); each direction's set-point uses the load cylinder's area for it.\n\n"
    "The contact comes from soil-sinkage's JSON (--contact FILE, or - for stdin) or is computed\n"
    "directly from --soil (default fertile-loam, as soil-sinkage's) and --tractor with the same\n"
    "options as soil-sinkage; both give identical bytes. Output: CSV, preceded by '#' lines with the\n"
    "provenance (one JSON object), written with the first valid row. A file manoeuvre's log (comma,\n"
    "tab, or semicolon with decimal commas, from its header line) is read and checked whole before\n"
    "the first row. An option the manoeuvre does not use is refused (exit 64).\n\n"
    "Steering while driving (--model transient, share/doc/model.md section 10): each wheel's shear\n"
    "builds up with the soil's shear displacement on a contact that rolls, sample by sample, at the\n"
    "tractor's speed: --speed-m-per-s for the analytic manoeuvres, or a v_m_per_s column in a file\n"
    "manoeuvre or the --stream input. It needs --soil (the soil's shear-deformation modulus, on a\n"
    "deformable soil its elastic unloading modulus, and the tractor's wheelbase and track come from\n"
    "the catalogs) and adds the columns v_m_per_s, M_sh_R_Nm, M_sh_L_Nm, mobilised_R, mobilised_L,\n"
    "sinkage_R_m, sinkage_L_m, M_roll_R_Nm, M_roll_L_Nm, M_bu_R_Nm, M_bu_L_Nm (section 14: each\n"
    "wheel's sinkage, and its rolling-resistance and bulldozing moments about the kingpin's ground\n"
    "point; M = cos(delta) (M_sh + M_roll + M_bu) + M_lift). A locked wheel (--wheel locked) cannot\n"
    "drive. --conventions scm switches to Chrono SCM's contact conventions, for validation against\n"
    "Chrono SCM only.\n\n"
    "Exit status: 0 ok, 64 usage, 65 bad data, 66 unreadable input, 73 cannot create output,\n"
    "74 write error, 70 internal error.";

struct Options {
  DutyCycleRequest request;
  std::optional<double> speed_m_per_s;
  std::string transient_grid;
  std::optional<std::string> conventions;  ///< checked by the options table (model_options.hpp)
  std::string contact;
  ContactCliOptions contact_options;
  std::string from_lock = "left";
  std::string to_lock = "right";
  std::string input = "-";
  std::string time_unit;
  std::string output;
};

/// The options each manoeuvre takes beyond the common ones: the one place that says which
/// manoeuvre uses which option (README, "Options that do not apply").
const ModeOptionTable maneuver_modes = {
    {"--maneuver lock-to-lock", {"--wheel-rate-deg-per-s", "--return", "--from-lock", "--sample-rate-hz"}},
    {"--maneuver sine", {"--amplitude-deg", "--frequency-hz", "--cycles", "--sample-rate-hz"}},
    {"--maneuver ramp-hold", {"--target-deg", "--wheel-rate-deg-per-s", "--hold-s", "--sample-rate-hz"}},
    {"--maneuver headland", {"--to-lock", "--wheel-rate-deg-per-s", "--hold-s", "--sample-rate-hz"}},
    {"--maneuver file", {"--input", "--time-unit", "--sample-rate-hz"}},
    {"--stream", {}},  // its samples come as they are: no rate, no shape
};

/// The options only a preset takes (README, "Options that do not apply"); --speed-m-per-s and
/// --transient-grid have messages of their own first.
const ModeOptionTable preset_modes = {
    {"--model paper", {}},
    {"--model extended", {}},
    {"--model transient", {"--speed-m-per-s", "--transient-grid", "--conventions"}},
};

void add_options(CLI::App& app, Options& o) {
  DutyCycleRequest& r = o.request;
  ManeuverSpec& m = r.maneuver;
  app.add_option("--contact", o.contact, "soil-sinkage JSON result: a file, or - for stdin");
  app.add_option("--soil", r.soil, "Soil catalog, to compute the contact directly (file or id)");
  app.add_option("--tractor", r.tractor, "Tractor catalog (linkage of any type, and the contact's tractor)")
      ->capture_default_str();
  app.add_option("--bench", r.bench,
                 "Bench catalog (steering unit, cylinders, pressure limit; a differential load cylinder's "
                 "chamber per valve)")
      ->capture_default_str();
  add_contact_options(app, o.contact_options, true);
  app.add_option("--maneuver", m.kind,
                 "lock-to-lock, sine, ramp-hold, headland (to the --to-lock stop at --wheel-rate-deg-per-s, "
                 "hold --hold-s, back), or file (a t_s,wheel_angle_deg[,v_m_per_s] log)")
      ->check(CLI::IsMember({"lock-to-lock", "sine", "ramp-hold", "headland", "file"}))
      ->capture_default_str();
  app.add_flag("--return", m.return_trip, "lock-to-lock: come back to the first end stop");
  app.add_option("--from-lock", o.from_lock, "lock-to-lock: start at the left (-u) or right (+u) end stop")
      ->check(CLI::IsMember({"left", "right"}))
      ->capture_default_str();
  app.add_option("--to-lock", o.to_lock, "headland: turn to the right (+u) or left (-u) end stop")
      ->check(CLI::IsMember({"left", "right"}))
      ->capture_default_str();
  add_number_option(app, "--wheel-rate-deg-per-s", m.wheel_rate_deg_per_s,
                    "Steering-wheel rate, deg/s (lock-to-lock, ramp-hold)");
  add_number_option(app, "--amplitude-deg", m.amplitude_deg, "sine: steering-wheel amplitude, deg");
  add_number_option(app, "--frequency-hz", m.frequency_hz, "sine: frequency, Hz");
  add_number_option(app, "--cycles", m.cycles, "sine: number of periods");
  add_number_option(app, "--target-deg", m.target_deg, "ramp-hold: steering-wheel angle to ramp to, deg");
  add_number_option(app, "--hold-s", m.hold_s, "ramp-hold, headland: time held at the target or lock, s");
  add_number_option(
      app, "--speed-m-per-s", o.speed_m_per_s,
      "transient: the tractor's speed, m/s, signed (reversing < 0), for every analytic manoeuvre "
      "(default 0, steering on the spot)");
  app.add_option("--transient-grid", o.transient_grid,
                 "transient: the shear field's cells NXxNY along the heading (even) and across the tyre "
                 "(default 32x16, share/doc/model.md section 10)");
  app.add_option_function<std::string>(
      "--conventions", [&o](const std::string& text) { o.conventions = text; },
      "transient: 'paper' (default: the paper's and section 6's contact) or 'scm' (Chrono SCM's "
      "shear limit c + sigma tan(phi), vertical normal stress, k_c/b_eff, no minimal imprint, no "
      "bulldozing; share/doc/model.md section 14): for validation against Chrono SCM only");
  app.add_option("--input", o.input, "file: the log to read (default stdin)")->capture_default_str();
  app.add_option("--time-unit", o.time_unit,
                 "file: the unit of the log's t_s column, s (confirms seconds where t_s looks like "
                 "milliseconds: whole-number steps over 1000 s or more) or ms (converted to seconds)")
      ->check(CLI::IsMember({"s", "ms"}));
  add_number_option(app, "--sample-rate-hz", r.sample_rate_hz,
                    "Output sample rate, Hz (the NI Scan Engine's 1 kHz)");
  add_number_option(app, "--omega-eps-deg-per-s", r.omega_eps_deg_per_s,
                    "Hub rate that regularises the direction sign tanh(gamma_dot/omega_eps), deg/s");
  app.add_flag("--stream", r.stream,
               "Read t_s,wheel_angle_deg lines on stdin and answer each with its row at once "
               "(co-simulation); rates by backward difference");
  app.add_option("-o,--output", o.output, "Write to FILE atomically instead of standard output");
}

/// The combinations and values the options allow (Error(usage) otherwise).
void check_options(const CLI::App& app, const Options& o) {
  const DutyCycleRequest& r = o.request;
  const bool transient = o.contact_options.model == "transient";
  if (!transient && o.speed_m_per_s)
    throw_usage(
        "--speed-m-per-s drives the transient preset only (--model transient); the paper and extended "
        "presets stand the tractor still");
  if (!transient && !o.transient_grid.empty())
    throw_usage("--transient-grid applies to --model transient only");
  if (transient && !o.contact.empty())
    throw_usage("--model transient solves its own contact from the catalogs: give --soil, not --contact");
  if (transient && o.contact_options.wheel == "locked" && o.speed_m_per_s && *o.speed_m_per_s != 0.0)
    throw_usage(
        fmt::format("--wheel locked with --speed-m-per-s {}: a locked wheel cannot drive (it only "
                    "steers standing, model.md section 10)",
                    *o.speed_m_per_s));
  refuse_options_outside(app, preset_modes, "--model " + o.contact_options.model);
  refuse_options_outside(app, maneuver_modes, r.stream ? "--stream" : "--maneuver " + r.maneuver.kind);
  if (r.stream && app.count("--maneuver"))
    throw_usage("--stream reads its samples on stdin: it takes no --maneuver");
  if (!o.contact.empty() && !r.soil.empty())
    throw_usage(
        "give either --contact FILE|- (soil-sinkage's JSON) or --soil (compute it directly), not both");
  if (!o.contact.empty() && (app.count("--model") || app.count("--wheel") || app.count("--wheel-load") ||
                             app.count("--wheel-load-fraction") || app.count("--sinkage") ||
                             app.count("--tyre") || app.count("--inflation-bar")))
    throw_usage(
        "--model, --wheel, --wheel-load(-fraction), --sinkage, --tyre and --inflation-bar define the "
        "contact; with --contact they were already applied by soil-sinkage");
  if (r.stream && o.contact == "-")
    throw_usage("--stream reads the wheel samples on stdin; give --contact a file");
  if (r.maneuver.kind == "file" && o.input == "-" && o.contact == "-")
    throw_usage("--contact - and a file manoeuvre cannot both read stdin; use --input FILE");
  // A catalog on stdin would swallow the log (or the contact, or the stream) as JSON.
  if (r.stream || o.contact == "-" || (r.maneuver.kind == "file" && o.input == "-"))
    refuse_catalogs_on_stdin({{"--soil", r.soil},
                              {"--tractor", r.tractor},
                              {"--bench", r.bench},
                              {"--contact", o.contact},
                              {"--input", o.input}},
                             r.stream           ? "stream's samples"
                             : o.contact == "-" ? "contact (--contact -)"
                                                : "manoeuvre's log");
  const auto positive = [](const char* name, double v) {
    if (!(v > 0)) throw_usage(fmt::format("{} {}: expected a positive value", name, v));
  };
  positive("--sample-rate-hz", r.sample_rate_hz);
  positive("--omega-eps-deg-per-s", r.omega_eps_deg_per_s);
  positive("--wheel-rate-deg-per-s", r.maneuver.wheel_rate_deg_per_s);
  positive("--frequency-hz", r.maneuver.frequency_hz);
  positive("--cycles", r.maneuver.cycles);
  if (r.sample_rate_hz > 1e6)
    throw_usage(fmt::format("--sample-rate-hz {}: expected at most 1 MHz", r.sample_rate_hz));
  if (!(r.maneuver.hold_s >= 0))
    throw_usage(fmt::format("--hold-s {}: expected a time >= 0", r.maneuver.hold_s));
}

/// The request from the options; reads soil-sinkage's document when --contact names one.
DutyCycleRequest request_of(Options& o, std::istream& in) {
  DutyCycleRequest r = o.request;
  if (o.contact.empty() && r.soil.empty())
    r.soil = "fertile-loam";  // soil-sinkage's and dutycycle-rt's default
  r.contact_options = contact_case_options(o.contact_options);
  if (!o.time_unit.empty())
    r.maneuver.time_unit = o.time_unit == "ms" ? LogTimeUnit::milliseconds : LogTimeUnit::seconds;
  r.maneuver.speed_m_per_s = o.speed_m_per_s;
  if (o.contact_options.model == "transient") {
    r.transient = TransientRequest{};
    if (!o.transient_grid.empty())
      r.transient->grid = transient_grid_of(o.transient_grid, OptionDoor::command_line);
    if (o.conventions) r.transient->conventions = conventions_of(*o.conventions, OptionDoor::command_line);
  }
  r.maneuver.from_right = o.from_lock == "right";
  r.maneuver.to_left = o.to_lock == "left";
  r.log_name = o.input == "-" ? "<stdin>" : o.input;
  if (o.contact == "-")
    r.contact = ContactDocumentText{read_stream_bytes(in, "<stdin>"), "<stdin>"};
  else if (!o.contact.empty())
    r.contact = ContactDocumentText{read_file_bytes(o.contact), o.contact};
  return r;
}

/// A log on stdin or a FIFO is held in memory for its two passes; a larger one must be a file.
constexpr std::size_t max_log_bytes_on_stdin = std::size_t{1} << 30;

}  // namespace dutycycle_gen_cli

int dutycycle_gen(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
                  std::ostream& /*err*/) {
  using namespace dutycycle_gen_cli;
  CLI::App app(description, "dutycycle-gen");
  Options o;
  add_options(app, o);
  if (!parse_command_line(app, args, out)) return 0;
  check_options(app, o);
  const DutyCycleRun run(request_of(o, in));
  // Everything that can be checked before the first row is: a file log is read whole first
  // (from a file, or from stdin into memory), only the stream comes as it comes.
  std::optional<InputSource> log;
  std::istringstream log_on_stdin;
  std::unique_ptr<Maneuver> maneuver;
  if (!o.request.stream) {
    const bool file = o.request.maneuver.kind == "file";
    if (file && o.input != "-") log.emplace(o.input, in);
    // A log that cannot be read twice (stdin, a FIFO) is held in memory for its two passes.
    std::error_code ec;
    const bool seekable = log && std::filesystem::is_regular_file(o.input, ec);
    if (file && !seekable)
      log_on_stdin.str(read_stream_bytes(log ? log->stream() : in, log ? o.input : "<stdin>",
                                         max_log_bytes_on_stdin, "a log that is not a regular file"));
    if (log && !seekable) log.reset();
    maneuver = run.maneuver(log ? log->stream() : log_on_stdin);
  }
  OutputSink sink(o.output, out);
  if (o.request.stream)
    run.write_stream(in, "<stdin>", sink);
  else
    run.write_rows(*maneuver, sink);
  sink.commit();
  return 0;
}

}  // namespace dutycycle::apps
