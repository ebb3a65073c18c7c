#include "dutycycle/usecases/table_export.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/sha256.hpp"
#include "dutycycle/core/units.hpp"
#include "dutycycle/io/catalog_path.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/io/output_file.hpp"
#include "dutycycle/io/provenance.hpp"
#include "dutycycle/kinematics/steering_axles.hpp"
#include "dutycycle/kinematics/steering_unit.hpp"

namespace dutycycle {
namespace {

using oj = nlohmann::ordered_json;

TableIndex table_index(const std::string& name) {
  if (name == "u") return TableIndex::rod_position;
  if (name == "hub-angle") return TableIndex::hub_angle;
  if (name == "wheel-angle") return TableIndex::wheel_angle;
  throw_parameter("index",
                  fmt::format("unknown table index \"{}\" (expected u, hub-angle or wheel-angle)", name));
}

/// The index range of the whole stroke, for a constant-pressure table.
std::pair<double, double> stroke_range(TableIndex index, const Bench& bench,
                                       const std::optional<Tractor>& tractor) {
  const double half = bench.steering_cylinder.stroke_m / 2.0;
  if (index == TableIndex::rod_position) return {-half * units::mm_per_m, half * units::mm_per_m};
  if (index == TableIndex::wheel_angle) {
    const double lock = units::rad_to_deg(SteeringUnit(bench).wheel_angle_rad(half));
    return {-lock, lock};
  }
  // The hub angles at the tractor's own end stops (any axle type, model.md §13).
  const std::unique_ptr<SteeringAxle> axle = make_steering_axle(*tractor, bench, "");
  return {units::rad_to_deg(axle->at(axle->u_min()).gamma_R_rad),
          units::rad_to_deg(axle->at(axle->u_max()).gamma_R_rad)};
}

/// The paper's first scenario: fixed pressure thresholds over the whole stroke.
LookupTable constant_table(const TableExportRequest& r, TableIndex index, const Bench& bench,
                           Provenance& provenance) {
  const double bar = *r.constant_pressure_bar;
  if (bar > units::Pa_to_bar(bench.pressure_limit_Pa))
    throw_parameter("constant_pressure_bar", fmt::format("{} bar is above the bench's limit of {} bar", bar,
                                                         units::Pa_to_bar(bench.pressure_limit_Pa)));
  std::optional<Tractor> tractor;
  if (index == TableIndex::hub_angle) {
    const JsonDocument document = read_json_document(resolve_catalog(r.tractor, "tractors"));
    tractor = tractor_from_catalog(document);
    provenance.inputs.push_back({"tractor", tractor->id, document.sha256, document.path});
  }
  auto [lo, hi] = stroke_range(index, bench, tractor);
  const int points = r.points.value_or(2);
  provenance.parameters["constant_pressure_bar"] = bar;
  provenance.parameters["points"] = points;
  return constant_pressure_table(bench, index, r.from.value_or(lo), r.to.value_or(hi), points, bar);
}

/// The table of a duty cycle; its provenance continues the duty cycle's.
LookupTable duty_cycle_table(const TableExportRequest& r, TableIndex index,
                             const JsonDocument& bench_document, const Bench& bench, std::istream& in,
                             const std::string& source, Provenance& provenance,
                             std::vector<std::string>& notes) {
  HashingInput hashed(in);
  const DutyCycleBranches branches = read_duty_cycle(hashed.stream(), source, index);
  const oj& upstream = branches.upstream_provenance;
  oj parameters = provenance.parameters;
  if (upstream.is_object()) {
    for (const auto& i : upstream["inputs"])
      if (i["role"] == "bench" && i["sha256"] != bench_document.sha256)
        throw_data(
            fmt::format("{}: the duty cycle was computed for bench \"{}\" with other bytes than {}: pass "
                        "the same bench catalog to both tools",
                        source, i["id"].get<std::string>(), bench_document.source));
    provenance = downstream_provenance("lut-export", upstream);
  } else {
    notes.push_back(fmt::format("{} has no '# provenance:' line; the table records only its hash", source));
  }
  provenance.inputs.push_back({"duty-cycle", "duty-cycle", hashed.hex(), ""});  // a stream: no path
  TableOptions options;
  options.index = index;
  if (r.points)
    options.points = *r.points;
  else
    options.tolerance_N = r.tolerance_N;
  options.from = r.from;
  options.to = r.to;
  LookupTable table = build_table(branches, bench, options);
  parameters["points"] = r.points ? oj(*r.points) : oj(nullptr);
  parameters["tolerance_N"] = r.points ? oj(nullptr) : oj(r.tolerance_N);
  parameters["from"] = r.from ? oj(*r.from) : oj(nullptr);
  parameters["to"] = r.to ? oj(*r.to) : oj(nullptr);
  parameters["duty_cycle"] = upstream.is_object() ? upstream["parameters"] : oj(nullptr);
  provenance.parameters = parameters;
  return table;
}

}  // namespace

TableExport make_table_export(const TableExportRequest& r, std::istream& duty_cycle,
                              const std::string& source) {
  const TableIndex index = table_index(r.index);
  const JsonDocument bench_document = read_json_document(resolve_catalog(r.bench, "bench"));
  const Bench bench = bench_from_catalog(bench_document);
  std::optional<JsonDocument> calibration_document;
  std::optional<ValveCalibration> calibration;
  if (!r.valve_calibration.empty()) {
    calibration_document = read_json_document(r.valve_calibration);
    calibration = valve_calibration_from_document(*calibration_document);
  }
  TableExport e;
  Provenance provenance;
  provenance.tool = "lut-export";
  provenance.parameters = {{"index", r.index}};
  e.table = r.constant_pressure_bar
                ? constant_table(r, index, bench, provenance)
                : duty_cycle_table(r, index, bench_document, bench, duty_cycle, source, provenance, e.notes);
  const auto is_bench = [](const InputRecord& input) { return input.role == "bench"; };
  if (std::none_of(provenance.inputs.begin(), provenance.inputs.end(), is_bench))
    provenance.inputs.push_back({"bench", bench.id, bench_document.sha256, bench_document.path});
  if (calibration) {
    apply_valve_calibration(e.table, *calibration);
    provenance.inputs.push_back(
        {"valve-calibration", calibration->id, calibration_document->sha256, calibration_document->path});
  }
  e.metadata = table_metadata(e.table, bench, provenance_json(provenance));
  return e;
}

std::vector<std::string> write_table_export(const TableExport& e, TableFormat format, const std::string& path,
                                            TextSink& out, const SidecarChoice& choice) {
  const std::string bytes = table_bytes(e.table, e.metadata, format);
  const bool text = format == TableFormat::tsv || format == TableFormat::csv;
  std::string sidecar_file;
  std::vector<std::string> notes;
  if (text && choice.kind == SidecarChoice::Kind::at) sidecar_file = choice.path;
  if (text && choice.kind == SidecarChoice::Kind::beside) {
    if (!path.empty() && is_regular_output(path))
      sidecar_file = sidecar_path(path);
    else if (!path.empty())  // /dev/null.json, /dev/stdout.json, fifo.json: never beside a non-file
      notes.push_back(
          fmt::format("{} is not a regular file: no sidecar beside it (--sidecar PATH writes one elsewhere, "
                      "--sidecar none "
                      "leaves it out without this note)",
                      path));
  }
  const std::string name = path.empty() ? "-" : std::filesystem::path(path).filename().string();
  const std::string sidecar_text =
      sidecar_file.empty() ? "" : table_sidecar(e.metadata, name, format, sha256_hex(bytes)).dump(2) + "\n";
  if (path.empty()) {
    if (!sidecar_file.empty()) write_file_atomically(sidecar_file, sidecar_text);
    out.write(bytes);
    return notes;
  }
  AtomicOutputFile file(path);  // first, so that an unwritable place is named by the table's path
  file.write(bytes);
  if (sidecar_file.empty()) {
    file.commit();
    return notes;
  }
  AtomicOutputFile sidecar(sidecar_file);
  sidecar.write(sidecar_text);
  // The sidecar first, the table last: the table the DAQ loads is replaced only once its sidecar
  // is in place, and never before (an interruption leaves the old table, which --check then
  // refuses beside the new sidecar). Held signals keep the two renames together; only SIGKILL
  // can split them, and it leaves the table's temporary behind, which --check names.
  file.sync();  // the slow part (fsync) before the signals are held
  sidecar.sync();
  const SignalsHeld held;
  sidecar.commit();
  file.commit();
  return notes;
}

std::string table_export_summary(const TableExport& e) {
  const LookupTable& t = e.table;
  const oj& s = e.metadata["summary"];
  const std::string calibration =
      t.command_unit ? fmt::format("; below calibration A {} B {}", s["below_calibration_A"].get<int>(),
                                   s["below_calibration_B"].get<int>())
                     : "";
  return fmt::format(
      "{} points of {} from {:.6f} step {:.6f}; max error {:.3f} N at {:.6f}; passive-limited +u {} -u {}; "
      "pressure-limited A {} B {}{}",
      t.x.size(), index_column_name(t.index), t.x0, t.dx, t.max_error_N, t.max_error_at,
      s["passive_limited_pos"].get<int>(), s["passive_limited_neg"].get<int>(),
      s["pressure_limited_A"].get<int>(), s["pressure_limited_B"].get<int>(), calibration);
}

}  // namespace dutycycle
