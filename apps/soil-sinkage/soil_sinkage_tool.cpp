// soil-sinkage: how deep the tyre sinks and what torque the soil puts on the hub when the
// wheel is steered on the spot (model.md §5–6). A thin layer over the library.
#include <istream>
#include <optional>
#include <ostream>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/catalog_path.hpp"
#include "dutycycle/io/json_document.hpp"
#include "dutycycle/usecases/contact_report.hpp"
#include "dutycycle/usecases/contact_sweep.hpp"
#include "dutycycle_apps/cli_support.hpp"
#include "dutycycle_apps/tools.hpp"

namespace dutycycle::apps {
// The tool's options and help text, in a namespace of their own so that the tools' files can
// be compiled together (CMAKE_UNITY_BUILD).
namespace soil_sinkage_cli {

struct Options {
  std::string soil = "fertile-loam";
  std::string tractor = "t4-75-4rm";
  ContactCliOptions contact;
  std::string format = "json";
  std::string output;
  std::string from;
};

constexpr const char* description =
    "Contact and hub-torque model of one front wheel steered on the spot (share/doc/model.md\n"
    "sections 5-6 and 11).\n"
    "Solves the Bekker load balance for the contact angle and sinkage, then the shear, bulldozing,\n"
    "rolling and kingpin-lift torque terms. Catalogs are files or ids of the shipped catalogs.\n\n"
    "Tyre (share/doc/model.md section 11): --tyre rigid (default) is the paper's wheel; --tyre flexible\n"
    "(or --inflation-bar P) flattens the tyre where its ground pressure p_g = p_i + p_c is below the\n"
    "rigid wheel's peak pressure (Bekker's criterion; on asphalt always), and reports the mode used.\n\n"
    "Filter mode (--from): CSV rows whose header names the parameters that vary: wheel_load_N,\n"
    "sinkage_m (forced sinkage), inflation_pressure_Pa (implies the flexible tyre), and the soil keys\n"
    "friction_coefficient, n, k_c, k_phi, cohesion_Pa, friction_angle_deg, unit_weight_N_per_m3.\n"
    "One result row per input row, streamed.\n\n"
    "The contact here is static. Steering while driving (the transient preset, share/doc/model.md\n"
    "section 10) has a time and lives in dutycycle-gen (--model transient).\n\n"
    "Exit status: 0 ok, 64 usage, 65 bad data, 66 unreadable input, 73 cannot create output,\n"
    "74 write error, 70 internal error.";

}  // namespace soil_sinkage_cli

int soil_sinkage(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
                 std::ostream& err) {
  using namespace soil_sinkage_cli;
  CLI::App app(description, "soil-sinkage");
  Options o;
  app.add_option("--soil", o.soil, "Soil catalog: a file, or an id in soils/")->capture_default_str();
  app.add_option("--tractor", o.tractor, "Tractor catalog: a file, or an id in tractors/")
      ->capture_default_str();
  add_contact_options(app, o.contact);
  app.add_option("--format", o.format, "Output format: json or csv")
      ->check(CLI::IsMember({"json", "csv"}))
      ->capture_default_str();
  app.add_option("-o,--output", o.output, "Write to FILE atomically instead of standard output");
  app.add_option("--from", o.from,
                 "Filter mode: read CSV parameter rows from FILE or '-' (stdin), write CSV");
  if (!parse_command_line(app, args, out)) return 0;

  const ContactCaseOptions contact_options = contact_case_options(o.contact);
  if (o.from == "-")
    refuse_catalogs_on_stdin({{"--soil", o.soil}, {"--tractor", o.tractor}}, "filter's rows");
  if (!o.from.empty() && o.format != "csv" && app.count("--format") > 0)
    throw_usage("--from writes CSV; --format json is for a single case");

  const JsonDocument soil_document = read_json_document(resolve_catalog(o.soil, "soils"));
  const JsonDocument tractor_document = read_json_document(resolve_catalog(o.tractor, "tractors"));
  OutputSink sink(o.output, out);
  if (!o.from.empty()) {
    // The catalog case checks the catalogs and options; the rows then vary its parameters.
    const ContactCase base = solve_contact_case(soil_document, tractor_document, contact_options);
    InputSource input(o.from, in);
    write_contact_sweep(base, contact_options.sinkage_m, input.stream(), input.name(), sink);
    sink.commit();
    return 0;
  }
  const ContactCase c = solve_contact_case(soil_document, tractor_document, contact_options);
  const ContactSolution& rigid = c.tyre_contact.rigid;
  if (rigid.forced_sinkage && c.tyre_contact.flat)
    err << fmt::format(
        "soil-sinkage: note: with the forced sinkage {} m the rigid wheel's peak pressure exceeds the "
        "ground pressure, so the flexible tyre flattens; its sinkage z_0 = {:.6f} m replaces the forced "
        "one\n",
        *contact_options.sinkage_m, c.contact.sinkage_m);
  else if (rigid.forced_sinkage && rigid.minimal_imprint)
    err << fmt::format(
        "soil-sinkage: note: the forced sinkage {} m gives a contact shorter than "
        "the tyre width; the minimal imprint raises it to {:.6f} m\n",
        *contact_options.sinkage_m, rigid.sinkage_m);
  if (o.format == "csv")
    sink.write(contact_csv_header() + contact_csv_row(c.tyre_contact, c.terms));
  else
    sink.write(c.report.dump(2) + "\n");
  sink.commit();
  return 0;
}

}  // namespace dutycycle::apps
