#pragma once
// Catalog and document loading: parse with line/column errors, check "$schema", validate.
#include <nlohmann/json.hpp>
#include <string>

namespace dutycycle {

/// The deepest nesting any document may have (catalogs are a few levels deep, the C library's
/// options one): bounded while parsing, before any recursive walk (validation, printing,
/// destruction) could come near a small thread's stack limit on hostile input.
inline constexpr int json_max_depth = 64;

/// A JSON document as read from disk, with what provenance needs.
struct JsonDocument {
  std::string source;  ///< the path as given, used in every message
  std::string sha256;  ///< of the file's bytes
  std::string path;    ///< the file it was read from, absolute (the provenance's "path")
  nlohmann::json value;
};

/// Parses JSON text. Throws Error(data) "<source>:<line>:<column>: malformed JSON: ..." on
/// malformed or truncated input, and on duplicate keys within one object (they would otherwise
/// silently keep the last value).
nlohmann::json parse_json_text(const std::string& text, const std::string& source);
/// The same, keeping the document's key order (for documents whose parts are copied into
/// another, such as an upstream tool's provenance).
nlohmann::ordered_json parse_ordered_json_text(const std::string& text, const std::string& source);

/// Reads and parses a file (no validation): the bytes' hash is kept for provenance.
JsonDocument read_json_document(const std::string& path);

/// Validates an in-memory document; `source` names it in messages.
void validate_json(const nlohmann::json& value, const std::string& schema_name, const std::string& source);

/// "/a/0/b" style pointer from a list of keys (used by the physical-sense checks as well).
std::string json_pointer_string(const nlohmann::json::json_pointer& pointer);

}  // namespace dutycycle
