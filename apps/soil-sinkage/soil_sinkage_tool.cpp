// soil-sinkage: how deep the tyre sinks and what torque the soil puts on the hub when the
// wheel is steered on the spot (MODEL.md §5–6). A thin layer over the library.
#include <istream>
#include <optional>
#include <ostream>

#include <fmt/format.h>

#include "dutycycle/catalog_path.hpp"
#include "dutycycle/contact_report.hpp"
#include "dutycycle/csv_reader.hpp"
#include "dutycycle/error.hpp"
#include "dutycycle/json_document.hpp"
#include "dutycycle_apps/cli_support.hpp"
#include "dutycycle_apps/tools.hpp"

namespace dutycycle::apps {
namespace {

struct Options {
  std::string soil = "fertile-loam";
  std::string tractor = "t4-75-4rm";
  std::string model = "paper";
  std::string wheel;
  std::optional<double> wheel_load_N;
  std::optional<double> wheel_load_fraction;
  std::optional<double> sinkage_m;
  std::string format = "json";
  std::string output;
  std::string from;
};

constexpr const char* description =
    "Contact and hub-torque model of one front wheel steered on the spot (MODEL.md sections 5-6).\n"
    "Solves the Bekker load balance for the contact angle and sinkage, then the shear, bulldozing,\n"
    "rolling and kingpin-lift torque terms. Catalogs are files or ids of the shipped catalogs.\n\n"
    "Filter mode (--from): CSV rows whose header names the parameters that vary: wheel_load_N,\n"
    "sinkage_m (forced sinkage), and the soil keys friction_coefficient, n, k_c, k_phi,\n"
    "cohesion_Pa, friction_angle_deg, unit_weight_N_per_m3. One result row per input row, streamed.\n\n"
    "Exit status: 0 ok, 64 usage, 65 bad data, 66 unreadable input, 73 cannot create output,\n"
    "74 write error, 70 internal error.";

/// One solve with everything the outputs need.
struct Solve {
  ContactSolution contact;
  TorqueTerms terms;
};

Solve solve(const Soil& soil, const Tractor& tractor, const TorqueOptions& torque, double W,
            std::optional<double> sinkage, const std::string& where) {
  Solve s;
  s.contact = solve_contact(soil, tractor.tyre, {W, sinkage}, where);
  s.terms = compute_torque_terms(soil, tractor, s.contact, torque);
  return s;
}

void run_filter(const Options& o, const Soil& catalog_soil, const Tractor& tractor,
                const TorqueOptions& torque, double default_W, std::istream& stdin_stream,
                OutputSink& sink) {
  InputSource input(o.from, stdin_stream);
  const std::string& source = input.name();
  CsvReader reader(input.stream(), source);
  const auto& header = reader.read_header();
  int wheel_load_column = -1, sinkage_column = -1;
  std::vector<std::pair<int, std::string>> soil_columns;
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string& name = header[i];
    if (name == "wheel_load_N") {
      wheel_load_column = static_cast<int>(i);
    } else if (name == "sinkage_m") {
      if (catalog_soil.rigid)
        throw_data(fmt::format("{}:{}: column \"sinkage_m\": the rigid surface \"{}\" does not sink",
                               source, reader.line_number(), catalog_soil.id));
      sinkage_column = static_cast<int>(i);
    } else {
      bool known = false;
      for (const char* key : soil_parameter_keys) known = known || name == key;
      if (!known)
        throw_data(fmt::format("{}:{}: unknown column \"{}\" (expected wheel_load_N, sinkage_m, "
                               "friction_coefficient, n, k_c, k_phi, cohesion_Pa, "
                               "friction_angle_deg, unit_weight_N_per_m3)",
                               source, reader.line_number(), name));
      if (catalog_soil.rigid && name != "friction_coefficient")
        throw_data(fmt::format("{}:{}: column \"{}\": the rigid surface \"{}\" has no soil "
                               "parameters",
                               source, reader.line_number(), name, catalog_soil.id));
      soil_columns.emplace_back(static_cast<int>(i), name);
    }
  }
  sink.write(contact_csv_header());
  std::vector<std::string> fields;
  while (reader.next(fields)) {
    const std::string where = reader.where();
    Soil soil = catalog_soil;
    for (const auto& [index, key] : soil_columns) set_soil_parameter(soil, key, reader.number(fields, index));
    check_soil(soil, where);
    const double W = wheel_load_column >= 0 ? reader.number(fields, wheel_load_column) : default_W;
    std::optional<double> sinkage = o.sinkage_m;
    if (sinkage_column >= 0) sinkage = reader.number(fields, sinkage_column);
    const Solve s = solve(soil, tractor, torque, W, sinkage, where);
    sink.write(contact_csv_row(s.contact, s.terms));
  }
}

}  // namespace

int soil_sinkage(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
                 std::ostream& err) {
  CLI::App app(description, "soil-sinkage");
  Options o;
  app.add_option("--soil", o.soil, "Soil catalog: a file, or an id in soils/")
      ->capture_default_str();
  app.add_option("--tractor", o.tractor, "Tractor catalog: a file, or an id in tractors/")
      ->capture_default_str();
  app.add_option("--model", o.model,
                 "Preset: 'paper' (the equations as printed) or 'extended' (physically "
                 "corrected, MODEL.md section 6)")
      ->check(CLI::IsMember({"paper", "extended"}))
      ->capture_default_str();
  app.add_option("--wheel", o.wheel,
                 "Extended preset only: 'rolling' (default; the wheel turns freely about its "
                 "axle) or 'locked' (a braked wheel)")
      ->check(CLI::IsMember({"rolling", "locked"}));
  auto* load = add_number_option(app, "--wheel-load", o.wheel_load_N,
                              "Load W on the modelled wheel, N (default: fraction x front-axle load)");
  auto* fraction = add_number_option(app, "--wheel-load-fraction", o.wheel_load_fraction,
                                  "Share of the front-axle load on the modelled wheel (default "
                                  "1.0 for paper, 0.5 for extended)");
  load->excludes(fraction);
  add_number_option(app, "--sinkage", o.sinkage_m,
                 "Forced static sinkage zs, m: replaces the load balance (a stuck wheel)");
  app.add_option("--format", o.format, "Output format: json or csv")
      ->check(CLI::IsMember({"json", "csv"}))
      ->capture_default_str();
  app.add_option("-o,--output", o.output, "Write to FILE atomically instead of standard output");
  app.add_option("--from", o.from,
                 "Filter mode: read CSV parameter rows from FILE or '-' (stdin), write CSV");
  if (!parse_command_line(app, args, out)) return 0;

  const ModelPreset preset = o.model == "paper" ? ModelPreset::paper : ModelPreset::extended;
  if (preset == ModelPreset::paper && !o.wheel.empty())
    throw_usage("--wheel applies to --model extended only (the paper preset has no wheel freedom)");
  const TorqueOptions torque{preset, o.wheel == "locked" ? WheelFreedom::locked : WheelFreedom::rolling};
  if (o.wheel_load_N) {
    if (!(*o.wheel_load_N > 0)) throw_usage(fmt::format("--wheel-load {}: expected a positive load in N", *o.wheel_load_N));
  }
  if (o.wheel_load_fraction) {
    if (!(*o.wheel_load_fraction > 0 && *o.wheel_load_fraction <= 1))
      throw_usage(fmt::format("--wheel-load-fraction {}: expected a fraction in (0, 1]", *o.wheel_load_fraction));
  }
  if (o.sinkage_m && !(*o.sinkage_m > 0))
    throw_usage(fmt::format("--sinkage {}: expected a positive sinkage in m", *o.sinkage_m));
  if (!o.from.empty() && o.format != "csv" && app.count("--format") > 0)
    throw_usage("--from writes CSV; --format json is for a single case");

  const std::string soil_path = resolve_catalog(o.soil, "soils");
  const std::string tractor_path = resolve_catalog(o.tractor, "tractors");
  const JsonDocument soil_document = read_json_document(soil_path);
  const Soil soil = soil_from_catalog(soil_document);
  const JsonDocument tractor_document = read_json_document(tractor_path);
  const Tractor tractor = tractor_from_catalog(tractor_document);
  if (soil.rigid && o.sinkage_m)
    throw_usage(fmt::format("--sinkage: the rigid surface \"{}\" does not sink", soil.id));

  const double fraction_used = o.wheel_load_fraction.value_or(default_wheel_load_fraction(preset));
  const double W = o.wheel_load_N.value_or(fraction_used * tractor.front_axle_load_N);

  OutputSink sink(o.output, out);
  if (!o.from.empty()) {
    run_filter(o, soil, tractor, torque, W, in, sink);
    sink.commit();
    return 0;
  }
  const Solve s = solve(soil, tractor, torque, W, o.sinkage_m, "");
  if (s.contact.forced_sinkage && s.contact.minimal_imprint)
    err << fmt::format("soil-sinkage: note: the forced sinkage {} m gives a contact shorter than "
                       "the tyre width; the minimal imprint raises it to {:.6f} m\n",
                       *o.sinkage_m, s.contact.sinkage_m);
  if (o.format == "csv") {
    sink.write(contact_csv_header() + contact_csv_row(s.contact, s.terms));
  } else {
    Provenance provenance;
    provenance.tool = "soil-sinkage";
    provenance.inputs = {{"soil", soil.id, soil_document.sha256},
                         {"tractor", tractor.id, tractor_document.sha256}};
    provenance.parameters = {
        {"model", o.model},
        {"wheel", preset == ModelPreset::paper ? nlohmann::ordered_json(nullptr)
                                               : nlohmann::ordered_json(to_string(torque.wheel))},
        {"wheel_load_fraction", o.wheel_load_N ? nlohmann::ordered_json(nullptr)
                                               : nlohmann::ordered_json(fraction_used)},
        {"wheel_load_N", W},
        {"forced_sinkage_m", o.sinkage_m ? nlohmann::ordered_json(*o.sinkage_m)
                                         : nlohmann::ordered_json(nullptr)}};
    sink.write(contact_report_json(soil, tractor, s.contact, s.terms, provenance).dump(2) + "\n");
  }
  sink.commit();
  return 0;
}

}  // namespace dutycycle::apps
