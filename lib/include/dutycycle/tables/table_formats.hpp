#pragma once
// The table's file formats (tsv, csv, json, tdms), its provenance sidecar, and the checker
// that validates a table before it goes onto the DAQ.
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "dutycycle/model/bench.hpp"
#include "dutycycle/tables/lookup_table.hpp"

namespace dutycycle {

enum class TableFormat { tsv, csv, json, tdms };
TableFormat table_format_from_name(const std::string& name);  ///< "tsv", "csv", "json", "tdms"
std::string to_string(TableFormat format);

/// Index, grid rule and achieved error, bench limits, the flag summary and the provenance: the
/// metadata every format carries (sidecar for tsv/csv, properties for json/tdms).
nlohmann::ordered_json table_metadata(const LookupTable& table, const Bench& bench,
                                      const nlohmann::ordered_json& provenance);

/// The table's bytes in a format. Text formats: one header line and the rows, '.' decimals,
/// fixed decimals per column, nothing else (what LabVIEW's delimited-spreadsheet reader takes).
std::string table_bytes(const LookupTable& table, const nlohmann::ordered_json& metadata, TableFormat format);

/// The sidecar of a tsv/csv table: its metadata plus the table file's name and SHA-256.
nlohmann::ordered_json table_sidecar(const nlohmann::ordered_json& metadata,
                                     const std::string& table_file_name, TableFormat format,
                                     const std::string& table_sha256);
/// Where the sidecar of a table file lives: "<file>.json".
std::string sidecar_path(const std::string& table_path);

/// Checks a table file: format recognised, schema (json), index strictly increasing and evenly
/// spaced as its metadata says, every value finite, forces ≥ 0, set-points within [0, limit]
/// and consistent with the forces, flags 0/1, and for tsv/csv a sidecar whose SHA-256 matches.
/// Throws Error(data) (or no_input) with the reason; a tsv/csv table whose sidecar describes
/// another table (an interrupted replacement of the pair) is told apart from a changed one.
struct TableCheck {
  std::string summary;  ///< one line: points, grid, limit, and the limited points per direction
  int passive_pos = 0, passive_neg = 0;  ///< passive-limited points toward +u and -u
  int limited_A = 0, limited_B = 0;      ///< pressure-limited points of valve A (+u) and B (-u)
  int limited() const { return passive_pos + passive_neg + limited_A + limited_B; }
};
/// `sidecar`: where a tsv/csv table's sidecar is, when not beside it ("" for FILE.json).
TableCheck check_table_file(const std::string& path, const std::string& sidecar = "");

/// The most a table file may hold for --check (1e6 points of a dozen columns, with room).
inline constexpr std::size_t max_table_bytes = std::size_t{256} << 20;

/// The error --strict raises (ExitCode::limited) for a table with limited points: `what` names
/// the table, the counts say where the bench cannot reproduce the loads.
[[noreturn]] void throw_limited(const std::string& what, int passive_pos, int passive_neg, int limited_A,
                                int limited_B);

}  // namespace dutycycle
