#include "dutycycle/rt/rt_options.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/json_document.hpp"
#include "dutycycle/usecases/model_options.hpp"

namespace dutycycle {
namespace {

using json = nlohmann::json;

/// A first pass over the text that checks what the JSON library would otherwise meet
/// unprepared: the nesting (bounded before any recursive walk: printing, validation or
/// destruction of a deep value overflows a small thread stack), numbers beyond a double's range
/// (the library's own error text never reaches the caller), and a key given twice at the top
/// level (a misspelt repeat is never silently dropped, as in the catalogs). The SAX parser it
/// drives is iterative.
class OptionsTextCheck : public nlohmann::json_sax<json> {
 public:
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t v, const string_t& raw) override {
    // strtod gives 0 for a magnitude below the smallest subnormal: a value the text did not say.
    if (v == 0.0 && raw.find_first_of("123456789") < raw.find_first_of("eE"))
      return fail(fmt::format("{}: below the smallest double (4.9e-324); give 0 or a larger magnitude",
                              bounded_excerpt(raw)));
    return value();
  }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(); }
  bool key(string_t& k) override {
    if (depth_ == 1) {
      key_ = k;
      if (!keys_.insert(k).second) {
        parameter_ = bounded_excerpt(k);
        message_ = "given twice in the options";
        return false;
      }
    }
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& e) override {
    if (e.id == 406)  // out_of_range.406: a number beyond a double
      return fail(fmt::format("{}: beyond the largest double (1.8e308)", bounded_excerpt(last_token)));
    message_ = fmt::format("options: not valid JSON at byte {} (near \"{}\")", position,
                           bounded_excerpt(last_token));
    return false;
  }

  /// The refusal (throws), if the pass stopped.
  [[noreturn]] void refuse() const {
    if (!parameter_.empty()) throw_parameter(parameter_, message_);
    throw_usage(message_);
  }

 private:
  bool value() { return true; }
  bool open() {
    if (++depth_ > json_max_depth) {
      message_ = fmt::format("options: nesting deeper than {} levels (the options are one object of scalars)",
                             json_max_depth);
      return false;
    }
    return true;
  }
  bool close() {
    --depth_;
    return true;
  }
  bool fail(std::string message) {
    // A value of a top-level key names it; otherwise the options as a whole.
    if (depth_ == 1 && !key_.empty()) parameter_ = bounded_excerpt(key_);
    message_ = parameter_.empty() ? "options: " + message : std::move(message);
    return false;
  }

  int depth_ = 0;
  std::string key_, parameter_, message_;
  std::set<std::string> keys_;
};

json parse_object(const std::string& text) {
  OptionsTextCheck check;
  if (!json::sax_parse(text, &check)) check.refuse();
  const json options = json::parse(text);  // checked: bounded, finite, no duplicate
  if (!options.is_object())
    throw_usage(
        fmt::format("options: {}: expected a JSON object", options.is_array() ? "an array" : "a scalar"));
  return options;
}

/// A value as a message may show it: bounded, whatever its size.
std::string shown(const json& value) {
  if (value.is_string()) return "\"" + bounded_excerpt(value.get_ref<const std::string&>()) + "\"";
  if (value.is_object()) return "an object";
  if (value.is_array()) return "an array";
  return bounded_excerpt(value.dump());  // a number, true, false, null
}

std::string known_keys() {
  std::string keys;
  for (const ModelOption& o : model_options()) keys += (keys.empty() ? "" : ", ") + std::string(o.key);
  return keys;
}

}  // namespace

DutyCycleRequest rt_request(const char* soil, const char* tractor, const char* bench,
                            const char* options_json) {
  // LabVIEW passes an unwired string as "", never NULL: both mean the default.
  const auto given = [](const char* text) { return std::string(text ? text : ""); };
  const std::string text = given(options_json);
  const json options = text.empty() ? json::object() : parse_object(text);
  ModelOptionValues values;
  for (const auto& [key, value] : options.items()) {
    const ModelOption* o = find_model_option(key);
    if (!o) throw_parameter(bounded_excerpt(key), fmt::format("unknown option (known: {})", known_keys()));
    if (o->type == OptionType::number) {
      if (!value.is_number()) throw_parameter(key, fmt::format("{}: expected a number", shown(value)));
      *values.number(key) = value.get<double>();
    } else {
      if (!value.is_string()) throw_parameter(key, fmt::format("{}: expected a string", shown(value)));
      *values.text(key) = value.get<std::string>();
    }
  }
  return stream_request(values, given(soil), given(tractor), given(bench), OptionDoor::options_json);
}

}  // namespace dutycycle
