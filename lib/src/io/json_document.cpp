#include "dutycycle/io/json_document.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>

#include <fmt/format.h>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/sha256.hpp"
#include "dutycycle/io/schema_registry.hpp"
#include "dutycycle/io/text_input.hpp"

namespace dutycycle {
namespace {

using nlohmann::json;

std::string escape_pointer_token(const std::string& token) {
  std::string out;
  for (char c : token) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

/// Where a parse error happened, as line and column (both 1-based) of byte offset `byte`.
std::pair<std::size_t, std::size_t> line_and_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

/// Tracks the path of the parser so that a duplicate key can be reported by JSON pointer.
template <class Json>
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(std::string source) : source_(std::move(source)) {}

  bool operator()(int depth, typename Json::parse_event_t event, Json& parsed) {
    // Catalogs are a few levels deep; bounding the depth keeps every later recursive walk
    // (validation, printing, destruction) far from the stack's limit on hostile input.
    if (depth > max_depth)
      throw_data(fmt::format("{}: {}: nesting deeper than {} levels (not a catalog)", source_, pointer(),
                             max_depth));
    using event_t = typename Json::parse_event_t;
    switch (event) {
      case event_t::object_start: frames_.push_back({true, {}, {}, 0}); break;
      case event_t::array_start: frames_.push_back({false, {}, {}, 0}); break;
      case event_t::key: {
        Frame& frame = frames_.back();
        frame.key = parsed.template get<std::string>();
        if (!frame.keys.insert(frame.key).second)
          throw_data(fmt::format("{}: {}: duplicate key \"{}\" (each key may appear once)", source_,
                                 pointer(), frame.key));
        break;
      }
      case event_t::object_end:
      case event_t::array_end:
        frames_.pop_back();
        advance();
        break;
      case event_t::value: advance(); break;
    }
    return true;
  }

 private:
  struct Frame {
    bool is_object;
    std::set<std::string> keys;
    std::string key;
    std::size_t index;
  };
  void advance() {
    if (!frames_.empty() && !frames_.back().is_object) ++frames_.back().index;
  }
  std::string pointer() const {
    std::string text;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.is_object && i + 1 == frames_.size() && f.keys.empty()) break;  // no key read yet
      text += "/" + (f.is_object ? escape_pointer_token(f.key) : std::to_string(f.index));
    }
    return text.empty() ? "/" : text;
  }
  static constexpr int max_depth = json_max_depth;
  std::string source_;
  std::vector<Frame> frames_;
};

/// valijson context ("<root>", "[key]", "[0]", ...) as a JSON pointer.
std::string pointer_from_context(const std::vector<std::string>& context) {
  std::string text;
  for (const std::string& item : context) {
    if (item.size() >= 2 && item.front() == '[' && item.back() == ']')
      text += "/" + escape_pointer_token(item.substr(1, item.size() - 2));
  }
  return text.empty() ? "/" : text;
}

std::string short_dump(const json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

/// The schema node that describes the value at `pointer` (following properties, items and
/// local $refs), or null if the walk leaves the schema.
const json* schema_node_at(const json& schema, const std::string& pointer) {
  const json* node = &schema;
  const auto resolve = [&](const json* n) {
    for (int hops = 0; n && n->is_object() && n->contains("$ref") && hops < 8; ++hops) {
      const std::string ref = n->at("$ref").get<std::string>();
      if (!ref.starts_with("#")) return static_cast<const json*>(nullptr);
      const json::json_pointer target(ref.substr(1));
      n = schema.contains(target) ? &schema.at(target) : nullptr;
    }
    return n;
  };
  node = resolve(node);
  std::size_t start = 1;
  while (node && start <= pointer.size() && pointer != "/") {
    const auto slash = pointer.find('/', start);
    const std::string token =
        pointer.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (node->contains("properties") && node->at("properties").contains(token))
      node = resolve(&node->at("properties").at(token));
    else if (node->contains("items"))
      node = resolve(&node->at("items"));
    else
      return nullptr;
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return node;
}

/// "expected <type>, <description>" from the schema node, for messages.
std::string expectation(const json* node) {
  if (!node || !node->is_object()) return {};
  std::vector<std::string> parts;
  if (node->contains("type")) parts.push_back("a " + node->at("type").dump());
  if (node->contains("enum")) parts.push_back("one of " + node->at("enum").dump());
  if (node->contains("const")) parts.push_back("exactly " + node->at("const").dump());
  for (const char* bound : {"minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"})
    if (node->contains(bound)) parts.push_back(std::string(bound) + " " + node->at(bound).dump());
  if (node->contains("pattern")) parts.push_back("matching " + node->at("pattern").dump());
  std::string text = parts.empty() ? "" : fmt::format("; expected {}", fmt::join(parts, ", "));
  if (node->contains("description")) text += " (" + node->at("description").get<std::string>() + ")";
  return text;
}

const valijson::Schema& compiled_schema(const std::string& schema_name) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<valijson::Schema>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[schema_name];
  if (!slot) {
    const json schema_document = json::parse(schema_text(schema_name));
    slot = std::make_unique<valijson::Schema>();
    valijson::SchemaParser parser;
    valijson::adapters::NlohmannJsonAdapter adapter(schema_document);
    parser.populateSchema(adapter, *slot);
  }
  return *slot;
}

/// Parses with line/column errors and the duplicate-key check, into either kind of document.
template <class Json>
Json parse_with_checks(const std::string& text, const std::string& source) {
  try {
    DuplicateKeyCheck<Json> check(source);
    return Json::parse(text, std::ref(check));
  } catch (const typename Json::parse_error& e) {
    const auto [line, column] = line_and_column(text, e.byte);
    std::string what = e.what();
    // nlohmann prefixes "[json.exception.parse_error.101] parse error at line 1, column 2: ".
    if (const auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
    throw Error(ExitCode::data, fmt::format("{}:{}:{}: malformed JSON: {}", source, line, column, what));
  } catch (const typename Json::out_of_range& e) {
    // A number beyond double's range ("2.1e790"; found by fuzz_valve_calibration).
    std::string what = e.what();
    if (const auto bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
    throw Error(ExitCode::data,
                fmt::format("{}: malformed JSON: {} (expected a finite number)", source, what));
  }
}

}  // namespace

std::string json_pointer_string(const json::json_pointer& pointer) {
  const std::string text = pointer.to_string();
  return text.empty() ? "/" : text;
}

json parse_json_text(const std::string& text, const std::string& source) {
  return parse_with_checks<json>(text, source);
}

nlohmann::ordered_json parse_ordered_json_text(const std::string& text, const std::string& source) {
  return parse_with_checks<nlohmann::ordered_json>(text, source);
}

void validate_json(const json& value, const std::string& schema_name, const std::string& source) {
  if (!value.is_object())
    throw_data(fmt::format("{}: /: expected a JSON object, found {}", source, short_dump(value)));
  const auto schema_it = value.find("$schema");
  if (schema_it == value.end())
    throw_data(fmt::format("{}: /$schema: missing; expected \"{}\"", source, schema_name));
  if (!schema_it->is_string() || schema_it->get<std::string>() != schema_name)
    throw_data(fmt::format("{}: /$schema: {} but expected \"{}\" (is this the right kind of file?)", source,
                           short_dump(*schema_it), schema_name));

  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(value);
  if (validator.validate(compiled_schema(schema_name), target, &results)) return;

  // Report the most specific error: the one with the deepest context.
  valijson::ValidationResults::Error error, best;
  std::size_t best_depth = 0;
  bool have = false;
  while (results.popError(error)) {
    if (!have || error.context.size() > best_depth) {
      best = error;
      best_depth = error.context.size();
      have = true;
    }
  }
  std::string pointer = pointer_from_context(best.context);
  // valijson reports an unknown key at its parent object; name the key itself.
  static const std::string unknown = "Object contains a property that could not be validated";
  if (best.description.starts_with(unknown)) {
    const auto open = best.description.rfind(": '");
    if (open != std::string::npos && best.description.size() > open + 5) {
      const std::string key = best.description.substr(open + 3, best.description.size() - open - 5);
      throw_data(
          fmt::format("{}: {}/{}: unknown key \"{}\" (not in {}; a misspelt key is never "
                      "silently ignored)",
                      source, pointer == "/" ? "" : pointer, escape_pointer_token(key), key, schema_name));
    }
  }
  std::string shown = "(missing)";
  try {
    const json::json_pointer ptr(pointer == "/" ? "" : pointer);
    if (value.contains(ptr)) shown = short_dump(value.at(ptr));
  } catch (const json::exception&) {
  }
  std::string description = best.description;
  if (description == "Failed to validate against additional properties schema" ||
      description.find("Failed to validate against schema associated with property name") == 0 ||
      description == "Failed to validate against a conditional schema set by if-then-else constraints.")
    description += " (a key that is not allowed here)";
  if (description.ends_with('.')) description.pop_back();
  const json schema_document = json::parse(schema_text(schema_name));
  throw_data(fmt::format("{}: {}: value {} violates {}: {}{}", source, pointer, shown, schema_name,
                         description, expectation(schema_node_at(schema_document, pointer))));
}

JsonDocument read_json_document(const std::string& path) {
  JsonDocument document;
  document.source = path;
  const std::string bytes = read_file_bytes(path);
  document.sha256 = sha256_hex(bytes);
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  document.path = ec ? path : absolute.lexically_normal().string();
  document.value = parse_json_text(bytes, path);
  return document;
}

}  // namespace dutycycle
