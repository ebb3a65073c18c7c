#pragma once
#include <string>

namespace dutycycle {

/// The data directory holding soils/, tractors/, share/bench/: $DUTYCYCLE_DATA_DIR if set,
/// otherwise the source tree the tools were built from.
std::string data_directory();

/// Resolves a catalog argument: an existing path is used as it is; a bare id such as
/// "fertile-loam" names `<data_directory>/<kind>/<id>.json` (kind: "soils", "tractors",
/// "share/bench"). Throws Error(no_input) listing the available ids otherwise.
std::string resolve_catalog(const std::string& argument, const std::string& kind);

}  // namespace dutycycle
