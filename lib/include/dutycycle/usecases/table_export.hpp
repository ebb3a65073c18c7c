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

/// Where a text table's sidecar goes: beside a regular output file (`path.json`), at a path of
/// its own, or nowhere (a device, a FIFO or standard output gets none unless one is named).
struct SidecarChoice {
  enum class Kind { beside, at, none } kind = Kind::beside;
  std::string path;  ///< for `at`
};

/// Writes the table: to `path` atomically, with its sidecar for the text formats, or to `out`
/// when path is empty. The sidecar is renamed into place before the table, both with the
/// catchable signals held: the table is the pair's commit point (README, "lut-export").
/// Returns what the user should know (a sidecar left out), one line each.
std::vector<std::string> write_table_export(const TableExport& table, TableFormat format,
                                            const std::string& path, TextSink& out,
                                            const SidecarChoice& sidecar = {});

/// The one-line summary: points, grid, error reached, limited and passive points.
std::string table_export_summary(const TableExport& table);

}  // namespace dutycycle
