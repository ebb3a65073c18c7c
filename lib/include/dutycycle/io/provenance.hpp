#pragma once
// What every written document carries so that it can be traced to its inputs: tool, version,
// input catalogs by id and SHA-256 of their bytes, every parameter. Never a clock or a host.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace dutycycle {

struct InputRecord {
  std::string role;  ///< "soil", "tractor", "bench", ...
  std::string id;
  std::string sha256;
  std::string path;  ///< the file it was read from (absolute); empty for a stream: no "path"
};

struct Provenance {
  std::string tool;
  std::vector<InputRecord> inputs;
  nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
  /// The tools earlier in the pipeline, [{"tool", "version"}, ...], first to last.
  nlohmann::ordered_json upstream = nlohmann::ordered_json::array();
};

/// {"tool", "version", "inputs": [...], "parameters": {...}, "upstream": [...] (when there
/// was a pipeline)}; version is this build's.
nlohmann::ordered_json provenance_json(const Provenance& provenance);

/// Throws Error(data) naming `source` unless `document` has the shape provenance_json writes
/// (an upstream document's provenance is copied into the next one, so it is checked first).
void check_provenance_shape(const nlohmann::ordered_json& document, const std::string& source);

/// The provenance of a document made from an upstream tool's document: the upstream's inputs in
/// their order, and its pipeline stages followed by the upstream tool itself. `upstream` must
/// have the shape provenance_json writes.
Provenance downstream_provenance(const std::string& tool, const nlohmann::ordered_json& upstream);

}  // namespace dutycycle
