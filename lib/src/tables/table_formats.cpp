#include "dutycycle/tables/table_formats.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "dutycycle/chain/load_generator.hpp"
#include "dutycycle/core/error.hpp"
#include "dutycycle/core/number_format.hpp"
#include "dutycycle/core/sha256.hpp"
#include "dutycycle/core/units.hpp"
#include "dutycycle/io/csv_reader.hpp"
#include "dutycycle/io/json_document.hpp"
#include "dutycycle/io/output_file.hpp"
#include "dutycycle/io/tdms_writer.hpp"
#include "dutycycle/io/text_input.hpp"

namespace dutycycle {
namespace {

using oj = nlohmann::ordered_json;

int count(const std::vector<int>& flags) {
  int n = 0;
  for (int f : flags) n += f;
  return n;
}

std::string unit_of(const std::string& column) {
  if (column.ends_with("_mm")) return "mm";
  if (column.ends_with("_deg")) return "deg";
  if (column.ends_with("_N")) return "N";
  if (column.ends_with("_bar")) return "bar";
  if (column.ends_with("_mA")) return "mA";
  if (column.ends_with("_duty_percent")) return "%";
  return "";
}

std::string text_table(const LookupTable& t, char delimiter) {
  const auto columns = table_columns(t);
  const auto values = table_values(t);
  std::string out;
  for (std::size_t c = 0; c < columns.size(); ++c) out += (c ? std::string(1, delimiter) : "") + columns[c];
  out += '\n';
  for (std::size_t k = 0; k < t.x.size(); ++k) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c) out += delimiter;
      out += format_fixed(values[c][k], column_decimals(columns[c]));
    }
    out += '\n';
  }
  return out;
}

/// The table as columns of numbers plus its metadata, whatever the format it was read from.
struct ReadTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;
  oj metadata;
};

ReadTable read_text_table(const std::string& path, const std::string& bytes, char delimiter,
                          const std::string& sidecar_override) {
  ReadTable r;
  std::istringstream in(bytes);
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true) {
      const auto end = line.find(delimiter, start);
      fields.push_back(line.substr(start, end - start));
      if (end == std::string::npos) break;
      start = end + 1;
    }
    if (line_number == 1) {
      r.columns = fields;
      r.values.assign(fields.size(), {});
      continue;
    }
    if (fields.size() != r.columns.size())
      throw_data(fmt::format("{}:{}: {} fields, expected {} (a table has one header line and rows only)",
                             path, line_number, fields.size(), r.columns.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double v = 0;
      if (!parse_finite_double(fields[c], v))
        throw_data(fmt::format("{}:{}: column {}: \"{}\" is not a finite number", path, line_number,
                               r.columns[c], fields[c]));
      r.values[c].push_back(v);
    }
  }
  const std::string sidecar = sidecar_override.empty() ? sidecar_path(path) : sidecar_override;
  std::error_code ec;
  if (!std::filesystem::exists(sidecar, ec))
    throw_data(
        fmt::format("{}: no provenance sidecar {} next to it: a table without its provenance does not "
                    "go onto the DAQ",
                    path, sidecar));
  const JsonDocument document = read_json_document(sidecar);
  validate_json(document.value, "lut-sidecar.schema.json", sidecar);
  r.metadata = oj::parse(document.value.dump());
  const std::string sha = sha256_hex(bytes);
  if (r.metadata["table"]["sha256"] != sha) {
    // A table that reads as a whole table of the grid its sidecar describes was changed after
    // it was written; one with another grid (or whose sidecar is newer) is the other half of an
    // interrupted replacement of the pair.
    // The table's temporary that a SIGKILL between the pair's renames left shows it for sure.
    const std::string& expected = r.metadata["table"]["sha256"].get_ref<const std::string&>();
    std::string interrupted;
    for (const std::string& temporary : stale_temporaries(path))
      if (sha256_hex(read_file_bytes(temporary, max_table_bytes)) == expected) interrupted = temporary;
    const oj& index = r.metadata["index"];
    const std::vector<double>& x = r.values.empty() ? std::vector<double>{} : r.values[0];
    const bool other_grid =
        x.size() != index["points"].get<std::size_t>() || x.size() < 2 ||
        std::abs(x[0] - index["x0"].get<double>()) > 1e-6 ||
        std::abs((x[1] - x[0]) - index["dx"].get<double>()) > 2e-6;  // 1e-6 printed, twice
    if (!interrupted.empty() || other_grid)
      throw_data(fmt::format(
          "{}: table and sidecar are from different runs: re-run the generation ({}; the sidecar {} "
          "describes {} points from {} step {}, the table has {})",
          path,
          interrupted.empty() ? "its grid is not the sidecar's"
                              : "an interrupted replacement left the sidecar's table in " + interrupted,
          sidecar, index["points"].get<std::size_t>(), index["x0"].get<double>(), index["dx"].get<double>(),
          x.size()));
    throw_data(
        fmt::format("{}: SHA-256 {} does not match the sidecar's {} (the table was changed after it was "
                    "written)",
                    path, sha, r.metadata["table"]["sha256"].get<std::string>()));
  }
  return r;
}

ReadTable read_json_table(const std::string& path, const std::string& bytes) {
  const nlohmann::json document = parse_json_text(bytes, path);
  validate_json(document, "lut.schema.json", path);
  ReadTable r;
  const oj ordered = oj::parse(bytes);
  r.metadata = ordered;
  for (const auto& [name, values] : ordered["columns"].items()) {
    r.columns.push_back(name);
    r.values.push_back(values.get<std::vector<double>>());
  }
  return r;
}

ReadTable read_tdms_table(const std::string& path, const std::string& bytes) {
  const TdmsContents t = read_tdms(bytes, path);
  ReadTable r;
  for (const TdmsProperty& p : t.file_properties)
    if (p.name == "dutycycle_metadata") {
      const auto* text = std::get_if<std::string>(&p.value);
      if (!text) throw_data(fmt::format("{}: property dutycycle_metadata is not a string", path));
      r.metadata = oj::parse(*text);
    }
  if (r.metadata.is_null())
    throw_data(fmt::format("{}: no dutycycle_metadata property (no provenance)", path));
  for (const TdmsChannel& c : t.group.channels) {
    r.columns.push_back(c.name);
    r.values.push_back(c.values);
  }
  return r;
}

}  // namespace

TableFormat table_format_from_name(const std::string& name) {
  if (name == "tsv") return TableFormat::tsv;
  if (name == "csv") return TableFormat::csv;
  if (name == "json") return TableFormat::json;
  if (name == "tdms") return TableFormat::tdms;
  throw_usage(fmt::format("unknown table format \"{}\" (expected tsv, csv, json or tdms)", name));
}

std::string to_string(TableFormat f) {
  switch (f) {
    case TableFormat::tsv: return "tsv";
    case TableFormat::csv: return "csv";
    case TableFormat::json: return "json";
    case TableFormat::tdms: break;
  }
  return "tdms";
}

/// The bench's limit and the load cylinder's area; a differential load cylinder names the
/// chamber and area each valve's set-point refers to (p_A_bar: valve A, the rod toward +u).
oj bench_metadata(const Bench& bench) {
  oj b = {{"id", bench.id}, {"pressure_limit_bar", units::Pa_to_bar(bench.pressure_limit_Pa)}};
  if (bench.load_cylinder.through_rod) {
    b["load_cylinder_area_m2"] = bench.load_cylinder.annulus_area_m2();
    return b;
  }
  b["load_chambers"] = {{"A", {{"chamber", bench.load_chamber(+1)}, {"area_m2", bench.load_area_m2(+1)}}},
                        {"B", {{"chamber", bench.load_chamber(-1)}, {"area_m2", bench.load_area_m2(-1)}}}};
  return b;
}

oj table_metadata(const LookupTable& t, const Bench& bench, const oj& provenance) {
  oj summary = {{"points", t.x.size()},
                {"passive_limited_pos", count(t.passive_pos)},
                {"passive_limited_neg", count(t.passive_neg)},
                {"pressure_limited_A", count(t.limited_A)},
                {"pressure_limited_B", count(t.limited_B)}};
  if (t.command_unit) {
    summary["below_calibration_A"] = count(t.below_A);
    summary["below_calibration_B"] = count(t.below_B);
  }
  return {
      {"index", {{"column", index_column_name(t.index)}, {"x0", t.x0}, {"dx", t.dx}, {"points", t.x.size()}}},
      {"grid",
       {{"rule", t.grid_rule},
        {"tolerance_N", t.grid_rule == "tolerance" ? oj(t.tolerance_N) : oj(nullptr)},
        {"max_error_N", t.max_error_N},
        {"max_error_at", t.max_error_at}}},
      {"bench", bench_metadata(bench)},
      {"command_unit", t.command_unit ? oj(*t.command_unit) : oj(nullptr)},
      {"summary", summary},
      {"provenance", provenance}};
}

std::string table_bytes(const LookupTable& t, const oj& metadata, TableFormat format) {
  if (format == TableFormat::tsv) return text_table(t, '\t');
  if (format == TableFormat::csv) return text_table(t, ',');
  const auto columns = table_columns(t);
  const auto values = table_values(t);
  if (format == TableFormat::json) {
    oj document = {{"$schema", "lut.schema.json"}};
    document.update(metadata);
    oj data = oj::object();
    for (std::size_t c = 0; c < columns.size(); ++c) data[columns[c]] = values[c];
    document["columns"] = data;
    return document.dump(2) + "\n";
  }
  TdmsGroup group{"lut", {}, {}};
  group.properties = {{"index_column", index_column_name(t.index)},
                      {"x0", t.x0},
                      {"dx", t.dx},
                      {"points", static_cast<std::uint64_t>(t.x.size())}};
  for (std::size_t c = 0; c < columns.size(); ++c) {
    TdmsChannel channel{columns[c], {{"unit_string", unit_of(columns[c])}}, values[c]};
    if (c > 0) {  // LabVIEW's waveform x-axis: start and increment of the evenly spaced index
      channel.properties.push_back({"wf_start_offset", t.x0});
      channel.properties.push_back({"wf_increment", t.dx});
      channel.properties.push_back({"wf_xname", index_column_name(t.index)});
      channel.properties.push_back({"wf_xunit_string", unit_of(index_column_name(t.index))});
    }
    group.channels.push_back(std::move(channel));
  }
  const std::vector<TdmsProperty> file_properties = {
      {"name", "dutycycle look-up table"},
      {"dutycycle_metadata", metadata.dump()},
      {"pressure_limit_bar", metadata["bench"]["pressure_limit_bar"].get<double>()}};
  return tdms_file_bytes(file_properties, group);
}

oj table_sidecar(const oj& metadata, const std::string& file_name, TableFormat format,
                 const std::string& sha) {
  oj sidecar = {{"$schema", "lut-sidecar.schema.json"},
                {"table", {{"file", file_name}, {"format", to_string(format)}, {"sha256", sha}}}};
  sidecar.update(metadata);
  return sidecar;
}

std::string sidecar_path(const std::string& table_path) { return table_path + ".json"; }

void throw_limited(const std::string& what, int passive_pos, int passive_neg, int limited_A, int limited_B) {
  throw Error(
      ExitCode::limited,
      fmt::format("{}: --strict: the bench cannot reproduce every point (passive-limited +u {} -u {}, "
                  "pressure-limited A {} B {}): widen the bench's limit or change the manoeuvre",
                  what, passive_pos, passive_neg, limited_A, limited_B));
}

TableCheck check_table_file(const std::string& path, const std::string& sidecar) {
  const std::string bytes = read_file_bytes(path, max_table_bytes);
  // The extension names the format; a file without one is recognised by its content.
  const std::string extension = std::filesystem::path(path).extension().string();
  ReadTable r;
  if (extension == ".tdms" || (extension.empty() && bytes.compare(0, 4, "TDSm") == 0))
    r = read_tdms_table(path, bytes);
  else if (extension == ".json" || (extension.empty() && !bytes.empty() && bytes.front() == '{'))
    r = read_json_table(path, bytes);
  else if (extension == ".tsv" || (extension.empty() && bytes.find('\t') != std::string::npos))
    r = read_text_table(path, bytes, '\t', sidecar);
  else if (extension == ".csv" || extension.empty())
    r = read_text_table(path, bytes, ',', sidecar);
  else
    throw_data(fmt::format("{}: unknown table format \"{}\" (expected .tsv, .csv, .json or .tdms)", path,
                           extension));
  if (r.columns.empty()) throw_data(fmt::format("{}: empty table", path));

  const oj& index = r.metadata["index"];
  const std::string index_column = index["column"];
  if (r.columns.empty() || r.columns[0] != index_column)
    throw_data(fmt::format("{}: first column is \"{}\", the metadata says the index is \"{}\"", path,
                           r.columns.empty() ? "" : r.columns[0], index_column));
  const std::vector<double>& x = r.values[0];
  const double x0 = index["x0"], dx = index["dx"];
  if (x.size() != index["points"].get<std::size_t>() || x.size() < 2)
    throw_data(
        fmt::format("{}: {} rows, the metadata says {}", path, x.size(), index["points"].get<std::size_t>()));
  // Text tables print the index to 1e-6: allow that rounding, nothing more.
  const double spacing_tolerance = 0.6e-6 + 1e-12 * std::abs(x0);
  for (std::size_t k = 1; k < x.size(); ++k)
    if (!(x[k] > x[k - 1]))
      throw_data(
          fmt::format("{}: row {}: {} = {} does not increase (previous {}): the index must be strictly "
                      "increasing",
                      path, k + 2, index_column, x[k], x[k - 1]));
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double expected = x0 + dx * static_cast<double>(k);
    if (std::abs(x[k] - expected) > spacing_tolerance)
      throw_data(fmt::format("{}: row {}: {} = {} but an even grid x0 + k*dx gives {:.6f}: not evenly spaced",
                             path, k + 2, index_column, x[k], expected));
  }
  const oj& bench = r.metadata["bench"];
  const double limit = bench["pressure_limit_bar"];
  const auto area_of = [&](const char* valve) -> double {
    return bench.contains("load_chambers") ? bench["load_chambers"][valve]["area_m2"]
                                           : bench["load_cylinder_area_m2"];
  };
  const auto column = [&](const std::string& name) -> const std::vector<double>& {
    for (std::size_t c = 0; c < r.columns.size(); ++c)
      if (r.columns[c] == name) return r.values[c];
    throw_data(fmt::format("{}: no column {}", path, name));
  };
  for (std::size_t c = 1; c < r.columns.size(); ++c) {
    const std::string& name = r.columns[c];
    if (r.values[c].size() != x.size())
      throw_data(
          fmt::format("{}: column {} has {} values, not {}", path, name, r.values[c].size(), x.size()));
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double v = r.values[c][k];
      const auto bad = [&](const char* expected) {
        throw_data(fmt::format("{}: row {}: {} = {}: expected {}", path, k + 2, name, v, expected));
      };
      if (!std::isfinite(v)) bad("a finite number");
      if (name.ends_with("_N") && v < 0) bad("a resisting force >= 0");
      if (name.ends_with("_bar") && !(v >= 0 && v <= limit + 1e-4))
        bad(fmt::format("a set-point within the bench's limit [0, {}] bar", limit).c_str());
      if (column_decimals(name) == 0 && v != 0 && v != 1) bad("a flag, 0 or 1");
    }
  }
  for (const auto& [p, f, valve] :
       {std::tuple{"p_A_bar", "force_pos_N", "A"}, std::tuple{"p_B_bar", "force_neg_N", "B"}}) {
    const auto& pressure = column(p);
    const auto& force = column(f);
    const double area = area_of(valve);
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double expected = std::min(units::Pa_to_bar(load_pressure_Pa(force[k], area)), limit);
      if (std::abs(pressure[k] - expected) > 1e-3)  // 4 printed decimals and a 1e-3 N force rounding
        throw_data(fmt::format("{}: row {}: {} = {} but {} = {} N gives {:.4f} bar", path, k + 2, p,
                               pressure[k], f, force[k], expected));
    }
  }
  TableCheck result;
  const auto flags = [&](const char* name) {
    const auto& values = column(name);
    return static_cast<int>(std::count(values.begin(), values.end(), 1.0));
  };
  result.passive_pos = flags("passive_pos");
  result.passive_neg = flags("passive_neg");
  result.limited_A = flags("limited_A");
  result.limited_B = flags("limited_B");
  result.summary = fmt::format(
      "{}: ok: {} points of {} from {} step {}, set-points within {} bar; passive-limited +u {} -u {}; "
      "pressure-limited A {} B {}",
      path, x.size(), index_column, x0, dx, limit, result.passive_pos, result.passive_neg, result.limited_A,
      result.limited_B);
  return result;
}

}  // namespace dutycycle
