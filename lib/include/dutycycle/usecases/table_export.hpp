#pragma once
// lut-export's use case: the DAQ's look-up table from a duty cycle, within the bench's limits
// and traceable to its inputs (model.md §7), and the files it is written to.
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dutycycle/io/text_sink.hpp"
#include "dutycycle/tables/lookup_table.hpp"
#include "dutycycle/tables/table_formats.hpp"

namespace dutycycle {

struct TableExportRequest {
  std::string bench = "paper-platform";         ///< catalog file or id: load-cylinder area, pressure limit
  std::string tractor = "t4-75-4rm";            ///< only a constant-pressure table on the hub angle reads it
  std::string valve_calibration;                ///< a measured calibration file; empty for none
  std::string index = "u";                      ///< u, hub-angle or wheel-angle
  std::optional<int> points;                    ///< an even grid of this many points, or
  double tolerance_N = 1.0;                     ///< the smallest even grid within this force error
  std::optional<double> from, to;               ///< grid range in index units
  std::optional<double> constant_pressure_bar;  ///< the paper's first scenario: a flat table, no duty cycle
};

struct TableExport {
  LookupTable table;
  nlohmann::ordered_json metadata;  ///< index, grid, bench, summary, provenance (table_metadata)
  std::vector<std::string> notes;   ///< what the user should know, one line each (no provenance upstream)
};

/// Builds the table from the duty cycle read from `duty_cycle` (named `source`), whose bench must
/// be the request's (same bytes), or the flat table of a constant pressure.
TableExport make_table_export(const TableExportRequest& request, std::istream& duty_cycle,
                              const std::string& source);

/// Writes the table: to `path` atomically, with its sidecar `path.json` for the text formats (a
/// table never stands without the sidecar that describes it), or to `out` when path is empty.
void write_table_export(const TableExport& table, TableFormat format, const std::string& path, TextSink& out);

/// The one-line summary: points, grid, error reached, limited and passive points.
std::string table_export_summary(const TableExport& table);

}  // namespace dutycycle
