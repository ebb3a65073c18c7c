// lut-export: the DAQ's look-up tables from a duty cycle, within the bench's limits and
// traceable to their inputs (model.md §7). A thin layer over the library.
#include <cmath>
#include <optional>
#include <ostream>
#include <sstream>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/output_file.hpp"
#include "dutycycle/io/text_input.hpp"
#include "dutycycle/tables/veristand_profile.hpp"
#include "dutycycle/usecases/table_export.hpp"
#include "dutycycle_apps/cli_support.hpp"
#include "dutycycle_apps/tools.hpp"

namespace dutycycle::apps {
// The tool's options and help text, in a namespace of their own so that the tools' files can
// be compiled together (CMAKE_UNITY_BUILD).
namespace lut_export_cli {

constexpr const char* description =
    "Look-up tables for the bench's DAQ from a duty cycle (dutycycle-gen's CSV on stdin or --input):\n"
    "per point of an evenly spaced index, the resisting force while the rod moves toward +u and\n"
    "toward -u, and the set-points of the valve active in each direction (A for +u, B for -u), each\n"
    "on the load cylinder's chamber for that direction (a differential one's differ: the sidecar's\n"
    "bench.load_chambers names them; share/doc/model.md sections 7 and 13).\n"
    "Passive-limited points (the model asks the generator to assist) are set to 0 and flagged;\n"
    "set-points above the bench's limit are clamped and flagged; both are summarised on stderr.\n"
    "tsv (default) and csv tables get a provenance sidecar <file>.json next to them with -o (a\n"
    "regular file only; --sidecar PATH puts it elsewhere, --sidecar none leaves it out).\n"
    "--format veristand-profile writes NI VeriStand's Profile Interpolation table (Profile Name,\n"
    "Position, Load[, Lower Limit, Upper Limit]): one profile per valve, the set-point (default) or\n"
    "the force as the load, the Monte Carlo p5/p95 band as the limits with --limits.\n"
    "--check FILE validates a table before it goes onto the DAQ and counts its limited points;\n"
    "--strict (generation or --check) makes any limited point an error (exit 79).\n\n"
    "Exit status: 0 ok, 64 usage, 65 bad data (or a table that fails --check), 66 unreadable\n"
    "input, 73 cannot create output, 74 write error, 79 limited points under --strict, 70 internal\n"
    "error.";

struct Options {
  TableExportRequest request;
  std::string input = "-";
  std::optional<double> points;
  std::optional<double> tolerance_N;
  std::string format = "tsv";
  std::string load = "set-point";  ///< veristand-profile: what its Load column holds
  std::string limits;              ///< veristand-profile: share/montecarlo's bands, as the limits
  std::string output;
  std::string check;
  std::string sidecar;
  bool strict = false;
};

/// The options each mode takes beyond the common ones (README, "Options that do not apply").
const ModeOptionTable lut_export_modes = {
    {"--check", {"--check", "--sidecar", "--strict"}},
    {"a table from a duty cycle",
     {"--input", "--index", "--points", "--tolerance-N", "--from", "--to", "--bench", "--valve-calibration",
      "--format", "-o", "--sidecar", "--strict"}},
    {"--constant-pressure",
     {"--constant-pressure", "--index", "--points", "--from", "--to", "--bench", "--tractor",
      "--valve-calibration", "--format", "-o", "--sidecar", "--strict"}},
};

void add_options(CLI::App& app, Options& o) {
  TableExportRequest& r = o.request;
  app.add_option("--input", o.input, "Duty-cycle CSV from dutycycle-gen, or - for stdin")
      ->capture_default_str();
  app.add_option("--index", r.index,
                 "Table index: u (rod position, column u_mm), hub-angle (right hub, hub_angle_deg) or "
                 "wheel-angle (steering wheel, wheel_angle_deg)")
      ->check(CLI::IsMember({"u", "hub-angle", "wheel-angle"}))
      ->capture_default_str();
  auto* points = add_number_option(app, "--points", o.points, "An even grid of N points (N >= 2)", "INT");
  auto* tolerance = add_number_option(app, "--tolerance-N", o.tolerance_N,
                                      "Or the smallest even grid whose linear interpolation reproduces every "
                                      "duty-cycle sample within this force error, N (default 1)");
  points->excludes(tolerance);
  add_number_option(app, "--from", r.from, "Grid start, index units (default: where both directions begin)");
  add_number_option(app, "--to", r.to, "Grid end, index units (default: where both directions end)");
  app.add_option("--bench", r.bench, "Bench catalog: load-cylinder areas per direction and pressure limit")
      ->capture_default_str();
  app.add_option("--tractor", r.tractor,
                 "Tractor catalog (only for --constant-pressure with --index hub-angle)")
      ->capture_default_str();
  app.add_option(
      "--valve-calibration", r.valve_calibration,
      "Measured valve calibration (schemas/valve-calibration.schema.json): adds the valve commands");
  app.add_option("--format", o.format,
                 "tsv (LabVIEW's delimited spreadsheet), csv, json, tdms (NI TDMS 2.0), or veristand-profile "
                 "(NI VeriStand's Profile Interpolation custom device: one profile per valve)")
      ->check(CLI::IsMember({"tsv", "csv", "json", "tdms", "veristand-profile"}))
      ->capture_default_str();
  app.add_option("--load", o.load,
                 "veristand-profile: the Load column, set-point (the active valve's, bar) or force (N)")
      ->check(CLI::IsMember({"set-point", "force"}))
      ->capture_default_str();
  app.add_option("--limits", o.limits,
                 "veristand-profile: share/montecarlo's bands.csv; its p5/p95 force band as the Lower/Upper "
                 "Limit columns (with --load force, --index u)");
  app.add_option("-o,--output", o.output, "Write to FILE atomically (and its sidecar FILE.json for tsv/csv)");
  app.add_option(
      "--check", o.check,
      "Validate a table file (with its sidecar), count its passive- and pressure-limited points per "
      "direction, and exit");
  app.add_option("--sidecar", o.sidecar,
                 "tsv/csv: the sidecar's path (default FILE.json beside a regular -o FILE; none beside a "
                 "device, FIFO or stdout), or 'none' to write none");
  app.add_flag("--strict", o.strict,
               "Any passive- or pressure-limited point is an error (exit 79): a table the bench cannot "
               "reproduce stops make and CI");
  add_number_option(app, "--constant-pressure", r.constant_pressure_bar,
                    "The paper's first scenario: a flat table at this set-point, bar, over the whole stroke "
                    "(reads no duty cycle)");
}

/// The values and combinations the options allow (Error(usage) otherwise), into the request.
void check_options(const CLI::App& app, Options& o) {
  TableExportRequest& r = o.request;
  if (o.points && !(*o.points >= 2 && *o.points <= 1e6 && *o.points == std::floor(*o.points)))
    throw_usage(fmt::format("--points {}: expected a whole number of points in [2, 1000000]", *o.points));
  if (o.tolerance_N && !(*o.tolerance_N > 0))
    throw_usage(fmt::format("--tolerance-N {}: expected a positive force error in N", *o.tolerance_N));
  if (r.from && r.to && !(*r.to > *r.from))
    throw_usage(fmt::format("--from {} --to {}: expected from < to", *r.from, *r.to));
  refuse_options_outside(app, lut_export_modes,
                         !o.check.empty()          ? "--check"
                         : r.constant_pressure_bar ? "--constant-pressure"
                                                   : "a table from a duty cycle");
  if (r.constant_pressure_bar && r.index != "hub-angle" && app.count("--tractor"))
    throw_usage(
        "--tractor gives a constant-pressure table the hub-angle range: it applies to --index hub-angle");
  const bool text = o.format == "tsv" || o.format == "csv";
  if (!o.sidecar.empty() && o.check.empty() && !text)
    throw_usage(
        fmt::format("--sidecar: only tsv and csv tables have a sidecar (a {} table has none)", o.format));
  if (o.sidecar.empty() && app.count("--sidecar")) throw_usage("--sidecar: expected a path or 'none'");
  if (!o.check.empty() && o.sidecar == "none")
    throw_usage("--check --sidecar none: a table is checked against its sidecar; give its path");
  if (r.constant_pressure_bar && !(*r.constant_pressure_bar >= 0))
    throw_usage(
        fmt::format("--constant-pressure {}: expected a set-point >= 0 bar", *r.constant_pressure_bar));
  if (o.format != "veristand-profile" && (app.count("--load") || app.count("--limits")))
    throw_usage("--load and --limits are for --format veristand-profile");
  if (!o.limits.empty() && o.load != "force")
    throw_usage("--limits: the bands are forces; give --load force for a profile with limits");
  if (!o.limits.empty() && r.index != "u")
    throw_usage("--limits: the bands are along the rod (u_mm); give --index u");
  if (o.points) r.points = static_cast<int>(*o.points);
  if (o.tolerance_N) r.tolerance_N = *o.tolerance_N;
}

/// A single-file format's bytes: to the path atomically, or to the sink.
void write_output(const std::string& bytes, const std::string& path, TextSink& sink) {
  if (path.empty()) {
    sink.write(bytes);
    return;
  }
  AtomicOutputFile file(path);
  file.write(bytes);
  file.commit();
}

}  // namespace lut_export_cli

int lut_export(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  using namespace lut_export_cli;
  CLI::App app(description, "lut-export");
  Options o;
  add_options(app, o);
  if (!parse_command_line(app, args, out)) return 0;
  check_options(app, o);
  if (!o.check.empty()) {
    const std::string bytes = read_file_bytes(o.check, max_table_bytes);
    if (is_veristand_profile(bytes)) {
      // A profile holds positions and loads only: its limited points are known to the table it
      // was made from (lut-export --strict at generation refuses them there).
      if (o.strict)
        throw_usage(
            fmt::format("--check {} --strict: a VeriStand profile carries no limit flags; check the "
                        "tsv table it was made from, or generate the profile with --strict",
                        o.check));
      out << check_veristand_profile(o.check, bytes) << '\n';
      return 0;
    }
    const TableCheck check = check_table_file(o.check, o.sidecar);
    if (o.strict && check.limited() > 0)
      throw_limited(o.check, check.passive_pos, check.passive_neg, check.limited_A, check.limited_B);
    out << check.summary << '\n';
    return 0;
  }
  const bool profile = o.format == "veristand-profile";
  const TableFormat format = profile ? TableFormat::csv : table_format_from_name(o.format);
  std::optional<ForceBands> bands;
  if (!o.limits.empty()) {
    std::istringstream text(read_file_bytes(o.limits));
    bands = read_force_bands(text, o.limits);
  }
  std::optional<InputSource> input;
  if (!o.request.constant_pressure_bar && o.input == "-")
    refuse_catalogs_on_stdin(
        {{"--bench", o.request.bench}, {"--valve-calibration", o.request.valve_calibration}}, "duty cycle");
  if (!o.request.constant_pressure_bar) input.emplace(o.input, in);
  const TableExport table =
      make_table_export(o.request, input ? input->stream() : in, input ? input->name() : "");
  for (const std::string& note : table.notes) err << "lut-export: note: " << note << '\n';
  if (o.strict) {  // before a byte is written: a refused table is not left for the DAQ
    const auto& s = table.metadata["summary"];
    const int counts[] = {s["passive_limited_pos"].get<int>(), s["passive_limited_neg"].get<int>(),
                          s["pressure_limited_A"].get<int>(), s["pressure_limited_B"].get<int>()};
    if (counts[0] + counts[1] + counts[2] + counts[3] > 0)
      throw_limited(o.output.empty() ? "the table" : o.output, counts[0], counts[1], counts[2], counts[3]);
  }
  SidecarChoice sidecar;
  if (o.sidecar == "none")
    sidecar.kind = SidecarChoice::Kind::none;
  else if (!o.sidecar.empty())
    sidecar = {SidecarChoice::Kind::at, o.sidecar};
  OutputSink sink("", out);
  if (profile)
    write_output(
        veristand_profile_bytes(table.table, profile_load_from_name(o.load), bands ? &*bands : nullptr),
        o.output, sink);
  else
    for (const std::string& note : write_table_export(table, format, o.output, sink, sidecar))
      err << "lut-export: note: " << note << '\n';
  sink.commit();
  err << "lut-export: " << table_export_summary(table) << '\n';
  return 0;
}

}  // namespace dutycycle::apps
