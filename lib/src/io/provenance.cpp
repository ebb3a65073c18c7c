#include "dutycycle/io/provenance.hpp"

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/version.hpp"

namespace dutycycle {

nlohmann::ordered_json provenance_json(const Provenance& p) {
  nlohmann::ordered_json inputs = nlohmann::ordered_json::array();
  for (const InputRecord& input : p.inputs) {
    nlohmann::ordered_json record = {{"role", input.role}, {"id", input.id}, {"sha256", input.sha256}};
    if (!input.path.empty()) record["path"] = input.path;
    inputs.push_back(record);
  }
  nlohmann::ordered_json document = {
      {"tool", p.tool}, {"version", version}, {"inputs", inputs}, {"parameters", p.parameters}};
  if (!p.upstream.empty()) document["upstream"] = p.upstream;
  return document;
}

// Found by fuzz_duty_cycle_table: a '# provenance:' line without "version" reached an unchecked
// lookup.
void check_provenance_shape(const nlohmann::ordered_json& p, const std::string& source) {
  const auto bad = [&](const std::string& what) {
    throw_data(fmt::format("{}: the '# provenance:' line is not a dutycycle provenance: {}", source, what));
  };
  if (!p.is_object()) bad("expected a JSON object");
  for (const char* key : {"tool", "version"})
    if (!p.contains(key) || !p[key].is_string()) bad(fmt::format("\"{}\" must be a string", key));
  if (!p.contains("parameters") || !p["parameters"].is_object()) bad("\"parameters\" must be an object");
  if (!p.contains("inputs") || !p["inputs"].is_array()) bad("\"inputs\" must be an array");
  for (const auto& input : p["inputs"])
    for (const char* key : {"role", "id", "sha256"})
      if (!input.is_object() || !input.contains(key) || !input[key].is_string())
        bad(fmt::format("every input needs a string \"{}\"", key));
  for (const auto& input : p["inputs"])
    if (input.contains("path") && !input["path"].is_string()) bad("an input's \"path\" must be a string");
  if (p.contains("upstream")) {
    if (!p["upstream"].is_array()) bad("\"upstream\" must be an array");
    for (const auto& stage : p["upstream"])
      for (const char* key : {"tool", "version"})
        if (!stage.is_object() || !stage.contains(key) || !stage[key].is_string())
          bad(fmt::format("every upstream stage needs a string \"{}\"", key));
  }
}

Provenance downstream_provenance(const std::string& tool, const nlohmann::ordered_json& upstream) {
  Provenance p;
  p.tool = tool;
  for (const auto& input : upstream["inputs"])
    p.inputs.push_back({input["role"], input["id"], input["sha256"], input.value("path", std::string())});
  if (upstream.contains("upstream")) p.upstream = upstream["upstream"];
  p.upstream.push_back({{"tool", upstream["tool"]}, {"version", upstream["version"]}});
  return p;
}

}  // namespace dutycycle
