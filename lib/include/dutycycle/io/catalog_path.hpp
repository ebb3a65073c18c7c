#pragma once
#include <string>

namespace dutycycle {

/// The data directory holding soils/, tractors/, the bench and schemas/: $DUTYCYCLE_DATA_DIR if
/// set; else <prefix>/share/dutycycle when the tool runs from an installed <prefix>/bin; else the
/// source tree the tools were built from.
std::string data_directory();

/// Resolves a catalog argument: an existing path is used as it is; a bare id such as
/// "fertile-loam" names `<data_directory>/<kind>/<id>.json` (kind: "soils", "tractors",
/// "bench" — share/bench in the source tree, bench/ when installed). Throws Error(no_input) listing the
/// available ids otherwise.
std::string resolve_catalog(const std::string& argument, const std::string& kind);

/// The catalog file of a bare id in `data_dir` (`<data_dir>/<kind>/<id>.json`; the bench in
/// share/bench or bench/), e.g. an FMU's resources folder. Throws Error(no_input) listing the
/// available ids otherwise.
std::string resolve_catalog_id(const std::string& id, const std::string& kind, const std::string& data_dir);

}  // namespace dutycycle
