#include "dutycycle/rt/rt_options.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/text_input.hpp"

namespace dutycycle {
namespace {

using json = nlohmann::json;

/// The object, refusing duplicate keys at the top level (a misspelt repeat is never silently
/// dropped, as in the catalogs).
json parse_object(const std::string& text) {
  std::set<std::string> keys;
  std::string duplicate;
  const json::parser_callback_t callback = [&](int depth, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::key && depth == 1 && !keys.insert(parsed.get<std::string>()).second)
      duplicate = parsed.get<std::string>();
    return true;
  };
  json options;
  try {
    options = json::parse(text, callback);
  } catch (const json::parse_error& e) {
    throw_usage(fmt::format("options: not valid JSON ({})", e.what()));
  }
  if (!options.is_object()) throw_usage(fmt::format("options: {}: expected a JSON object", options.dump()));
  if (!duplicate.empty()) throw_parameter(duplicate, "given twice in the options");
  return options;
}

double number(const json& options, const std::string& key) {
  const json& value = options.at(key);
  if (!value.is_number()) throw_parameter(key, fmt::format("{}: expected a number", value.dump()));
  return value.get<double>();
}

std::string text(const json& options, const std::string& key) {
  const json& value = options.at(key);
  if (!value.is_string()) throw_parameter(key, fmt::format("{}: expected a string", value.dump()));
  return value.get<std::string>();
}

void require(bool ok, const std::string& key, double value, const char* expected) {
  if (!ok) throw_parameter(key, fmt::format("{}: expected {}", value, expected));
}

}  // namespace

DutyCycleRequest rt_request(const char* soil, const char* tractor, const char* bench,
                            const char* options_json) {
  // LabVIEW passes an unwired string as "", never NULL: both mean the default.
  const auto given = [](const char* text) { return text && *text ? text : nullptr; };
  soil = given(soil);
  tractor = given(tractor);
  bench = given(bench);
  options_json = given(options_json);
  DutyCycleRequest r;
  r.stream = true;
  if (tractor) r.tractor = tractor;
  if (bench) r.bench = bench;
  const json options = options_json ? parse_object(options_json) : json::object();
  ContactCaseOptions& c = r.contact_options;
  for (const auto& [key, value] : options.items()) {
    if (key == "model") {
      const std::string model = text(options, key);
      if (model != "paper" && model != "extended" && model != "transient")
        throw_parameter(key, fmt::format("\"{}\": expected \"paper\", \"extended\" or \"transient\"", model));
      c.preset =
          model == "paper" ? ModelPreset::paper : ModelPreset::extended;  // transient: extended's contact
      if (model == "transient") r.transient = TransientRequest{};
    } else if (key == "wheel") {
      const std::string wheel = text(options, key);
      if (wheel != "rolling" && wheel != "locked")
        throw_parameter(key, fmt::format("\"{}\": expected \"rolling\" or \"locked\"", wheel));
      c.wheel = wheel == "locked" ? WheelFreedom::locked : WheelFreedom::rolling;
    } else if (key == "wheel_load_N") {
      c.wheel_load_N = number(options, key);
      require(*c.wheel_load_N > 0, key, *c.wheel_load_N, "a positive load in N");
    } else if (key == "wheel_load_fraction") {
      c.wheel_load_fraction = number(options, key);
      require(*c.wheel_load_fraction > 0 && *c.wheel_load_fraction <= 1, key, *c.wheel_load_fraction,
              "a fraction in (0, 1]");
    } else if (key == "sinkage_m") {
      c.sinkage_m = number(options, key);
      require(*c.sinkage_m > 0, key, *c.sinkage_m, "a positive sinkage in m");
    } else if (key == "omega_eps_deg_per_s") {
      r.omega_eps_deg_per_s = number(options, key);
      require(r.omega_eps_deg_per_s > 0, key, r.omega_eps_deg_per_s, "a positive rate in deg/s");
    } else if (key == "sample_rate_hz") {
      r.sample_rate_hz = number(options, key);
      require(r.sample_rate_hz > 0 && r.sample_rate_hz <= 1e6, key, r.sample_rate_hz,
              "a rate in (0, 1e6] Hz");
    } else if (key == "contact") {
      const std::string path = text(options, key);
      r.contact = ContactDocumentText{read_file_bytes(path), path};
    } else {
      throw_parameter(key,
                      "unknown option (known: model, wheel, wheel_load_N, wheel_load_fraction, sinkage_m, "
                      "omega_eps_deg_per_s, sample_rate_hz, contact)");
    }
  }
  if (c.wheel_load_N && c.wheel_load_fraction)
    throw_parameter("wheel_load_fraction", "give either wheel_load_N or wheel_load_fraction, not both");
  if (r.contact) {
    if (soil) throw_parameter("contact", "the contact is given: the soil must be null (it made the contact)");
    if (c.preset != ModelPreset::paper || r.transient || c.wheel || c.wheel_load_N || c.wheel_load_fraction ||
        c.sinkage_m)
      throw_parameter("contact",
                      "model, wheel, wheel_load_N, wheel_load_fraction and sinkage_m define the contact; "
                      "with a contact document they were already applied by soil-sinkage");
  } else {
    r.soil = soil ? soil : "fertile-loam";
  }
  return r;
}

}  // namespace dutycycle
