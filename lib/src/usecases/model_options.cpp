#include "dutycycle/usecases/model_options.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/units.hpp"
#include "dutycycle/io/text_input.hpp"
#include "dutycycle/model/tractor.hpp"
#include "dutycycle/terramechanics/transient/contact_conventions.hpp"

namespace dutycycle {
namespace {

// The inflation pressure's range is written out in the table below.
static_assert(max_inflation_pressure_Pa == 10e5, "the table's inflation_bar range says 10 bar");

bool positive(double v) { return v > 0; }

const std::array<ModelOption, 12> table{{
    {"model", "--model", OptionType::text, "`paper`, `extended`, `transient`", "paper",
     "the preset: the equations as printed, physically corrected (model.md section 6), or steering while "
     "driving (section 10: the step drives at its speed; needs the soil)",
     "\"paper\", \"extended\" or \"transient\""},
    {"wheel", "--wheel", OptionType::text, "`rolling`, `locked`", "rolling",
     "extended and transient: the wheel turns freely about its axle, or is braked (transient: standing only)",
     "\"rolling\" or \"locked\""},
    {"wheel_load_N", "--wheel-load", OptionType::number, "> 0 N", "fraction x front-axle load",
     "the load on the modelled wheel (not with wheel_load_fraction)", "a positive load in N"},
    {"wheel_load_fraction", "--wheel-load-fraction", OptionType::number, "(0, 1]", "1.0 paper, 0.5 extended",
     "the modelled wheel's share of the front-axle load", "a fraction in (0, 1]"},
    {"sinkage_m", "--sinkage", OptionType::number, "> 0 m", "the load balance",
     "a forced static sinkage (a stuck wheel)", "a positive sinkage in m"},
    {"tyre", "--tyre", OptionType::text, "`rigid`, `flexible`", "rigid",
     "the paper's rigid wheel, or the flexible tyre (model.md section 11)", "\"rigid\" or \"flexible\""},
    {"inflation_bar", "--inflation-bar", OptionType::number, "(0, 10] bar", "the tractor catalog's",
     "the tyre's inflation pressure; implies the flexible tyre",
     "an inflation pressure above 0 and at most 10 bar"},
    {"transient_grid", "--transient-grid", OptionType::text, "NXxNY, NX even in [2, 4096], NY in [1, 4096]",
     "32x16",
     "transient: the shear field's cells along the heading and across the tyre (model.md section 10)",
     "NXxNY with NX even in [2, 4096] and NY in [1, 4096] (e.g. 32x16)"},
    {"conventions", "--conventions", OptionType::text, "`paper`, `scm`", "paper",
     "transient: the contact's conventions, the paper's and model.md section 6's, or Chrono SCM's (its shear "
     "limit, vertical normal stress, k_c/b_eff; no minimal imprint, no bulldozing; section 14), for "
     "validation against Chrono SCM only",
     "\"paper\" or \"scm\""},
    {"omega_eps_deg_per_s", "--omega-eps-deg-per-s", OptionType::number, "> 0 deg/s", "0.5",
     "the hub rate that regularises the direction sign tanh(gamma_dot/omega_eps)",
     "a positive rate in deg/s"},
    {"sample_rate_hz", "--sample-rate-hz", OptionType::number, "(0, 1e6] Hz", "1000",
     "the DAQ's nominal scan rate (accepted; the step takes its rates from the samples' times)",
     "a rate in (0, 1e6] Hz"},
    {"contact", "--contact", OptionType::text, "a file", "solved from the soil",
     "a soil-sinkage result to use instead of solving the contact (then no soil)", "a file name"},
}};

bool number_ok(std::string_view key, double v) {
  if (!std::isfinite(v)) return false;
  if (key == "wheel_load_fraction") return v > 0 && v <= 1;
  if (key == "inflation_bar") return v > 0 && v <= units::Pa_to_bar(max_inflation_pressure_Pa);
  if (key == "sample_rate_hz") return v > 0 && v <= 1e6;
  return positive(v);  // wheel_load_N, sinkage_m, omega_eps_deg_per_s
}

bool text_ok(std::string_view key, std::string_view v) {
  if (key == "model") return v == "paper" || v == "extended" || v == "transient";
  if (key == "wheel") return v == "rolling" || v == "locked";
  if (key == "tyre") return v == "rigid" || v == "flexible";
  if (key == "conventions") return parse_conventions(v).has_value();
  if (key == "transient_grid") {
    TransientGrid grid;
    return parse_transient_grid(v, grid);
  }
  return !v.empty();  // contact
}

const ModelOption& option(std::string_view key) {
  const ModelOption* o = find_model_option(key);
  if (!o) throw Error(ExitCode::software, fmt::format("model option \"{}\" is not in the table", key));
  return *o;
}

std::string name(std::string_view key, OptionDoor door) {
  return std::string(door == OptionDoor::command_line ? option(key).flag : option(key).key);
}

[[noreturn]] void refuse_combination(std::string_view key, const std::string& message, OptionDoor door) {
  if (door == OptionDoor::command_line) throw_usage(message);
  throw_parameter(std::string(key), message);
}

const std::string& checked_text(std::string_view key, const std::optional<std::string>& value,
                                OptionDoor door) {
  if (!text_ok(key, *value))
    refuse_option(
        option(key),
        door == OptionDoor::options_json ? "\"" + bounded_excerpt(*value) + "\"" : bounded_excerpt(*value),
        door);
  return *value;
}

double checked_number(std::string_view key, const std::optional<double>& value, OptionDoor door) {
  check_option_number(key, *value, door);
  return *value;
}

}  // namespace

std::span<const ModelOption> model_options() { return table; }

const ModelOption* find_model_option(std::string_view key) {
  for (const ModelOption& o : table)
    if (o.key == key) return &o;
  return nullptr;
}

std::optional<std::string>* ModelOptionValues::text(std::string_view key) {
  if (key == "model") return &model;
  if (key == "wheel") return &wheel;
  if (key == "tyre") return &tyre;
  if (key == "transient_grid") return &transient_grid;
  if (key == "conventions") return &conventions;
  if (key == "contact") return &contact;
  return nullptr;
}

std::optional<double>* ModelOptionValues::number(std::string_view key) {
  if (key == "wheel_load_N") return &wheel_load_N;
  if (key == "wheel_load_fraction") return &wheel_load_fraction;
  if (key == "sinkage_m") return &sinkage_m;
  if (key == "inflation_bar") return &inflation_bar;
  if (key == "omega_eps_deg_per_s") return &omega_eps_deg_per_s;
  if (key == "sample_rate_hz") return &sample_rate_hz;
  return nullptr;
}

void refuse_option(const ModelOption& o, std::string_view shown, OptionDoor door) {
  if (door == OptionDoor::command_line)
    throw_usage(fmt::format("{} {}: expected {}", o.flag, shown, o.expected));
  throw_parameter(std::string(o.key), fmt::format("{}: expected {}", shown, o.expected));
}

void check_option_number(std::string_view key, double value, OptionDoor door) {
  if (!number_ok(key, value)) refuse_option(option(key), fmt::format("{}", value), door);
}

bool parse_transient_grid(std::string_view text, TransientGrid& g) {
  const auto x = text.find('x');
  const auto number = [](std::string_view part, int& value) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    return ec == std::errc() && end == part.data() + part.size() && !part.empty();
  };
  return x != std::string_view::npos && number(text.substr(0, x), g.cells_x) &&
         number(text.substr(x + 1), g.cells_y) && g.cells_x >= 2 && g.cells_x <= 4096 && g.cells_x % 2 == 0 &&
         g.cells_y >= 1 && g.cells_y <= 4096;
}

TransientGrid transient_grid_of(std::string_view text, OptionDoor door) {
  TransientGrid g;
  if (!parse_transient_grid(text, g))
    refuse_option(
        option("transient_grid"),
        door == OptionDoor::options_json ? "\"" + bounded_excerpt(text) + "\"" : bounded_excerpt(text), door);
  return g;
}

ContactConventions conventions_of(std::string_view text, OptionDoor door) {
  const std::optional<ContactConventions> c = parse_conventions(text);
  if (!c)
    refuse_option(
        option("conventions"),
        door == OptionDoor::options_json ? "\"" + bounded_excerpt(text) + "\"" : bounded_excerpt(text), door);
  return *c;
}

DutyCycleRequest stream_request(const ModelOptionValues& v, const std::string& soil,
                                const std::string& tractor, const std::string& bench, OptionDoor door) {
  DutyCycleRequest r;
  r.stream = true;
  if (!tractor.empty()) r.tractor = tractor;
  if (!bench.empty()) r.bench = bench;
  ContactCaseOptions& c = r.contact_options;
  const std::string model = v.model ? checked_text("model", v.model, door) : "paper";
  c.preset = model == "paper" ? ModelPreset::paper : ModelPreset::extended;  // transient: extended's contact
  if (v.wheel)
    c.wheel = checked_text("wheel", v.wheel, door) == "locked" ? WheelFreedom::locked : WheelFreedom::rolling;
  if (v.wheel_load_N) c.wheel_load_N = checked_number("wheel_load_N", v.wheel_load_N, door);
  if (v.wheel_load_fraction)
    c.wheel_load_fraction = checked_number("wheel_load_fraction", v.wheel_load_fraction, door);
  if (v.sinkage_m) c.sinkage_m = checked_number("sinkage_m", v.sinkage_m, door);
  if (v.tyre) c.tyre = checked_text("tyre", v.tyre, door) == "rigid" ? TyreModel::rigid : TyreModel::flexible;
  if (v.inflation_bar)
    c.inflation_pressure_Pa = units::bar_to_Pa(checked_number("inflation_bar", v.inflation_bar, door));
  if (v.omega_eps_deg_per_s)
    r.omega_eps_deg_per_s = checked_number("omega_eps_deg_per_s", v.omega_eps_deg_per_s, door);
  if (v.sample_rate_hz) r.sample_rate_hz = checked_number("sample_rate_hz", v.sample_rate_hz, door);
  if (c.wheel_load_N && c.wheel_load_fraction)
    refuse_combination("wheel_load_fraction",
                       fmt::format("give either {} or {}, not both", name("wheel_load_N", door),
                                   name("wheel_load_fraction", door)),
                       door);
  if (c.tyre == TyreModel::rigid && c.inflation_pressure_Pa)
    refuse_combination("inflation_bar",
                       fmt::format("{} implies {} flexible; it cannot be combined with {} rigid",
                                   name("inflation_bar", door), name("tyre", door), name("tyre", door)),
                       door);
  if (model == "transient") {
    r.transient = TransientRequest{};
    if (v.transient_grid) r.transient->grid = transient_grid_of(*v.transient_grid, door);
    if (v.conventions) r.transient->conventions = conventions_of(*v.conventions, door);
  } else {
    for (const auto& [key, given] : {std::pair{"transient_grid", v.transient_grid.has_value()},
                                     std::pair{"conventions", v.conventions.has_value()}})
      if (given)
        refuse_combination(
            key, fmt::format("{} applies to {} transient only", name(key, door), name("model", door)), door);
  }
  if (v.contact) {
    const std::string& path = checked_text("contact", v.contact, door);
    if (!soil.empty())
      refuse_combination("contact",
                         door == OptionDoor::command_line
                             ? "give either --contact FILE or --soil, not both"
                             : "the contact is given: the soil must be null (it made the contact)",
                         door);
    if (v.model || v.wheel || v.wheel_load_N || v.wheel_load_fraction || v.sinkage_m || v.tyre ||
        v.inflation_bar)
      refuse_combination("contact",
                         fmt::format("{}, {}, {}, {}, {}, {} and {} define the contact; with {} they were "
                                     "already applied by soil-sinkage",
                                     name("model", door), name("wheel", door), name("wheel_load_N", door),
                                     name("wheel_load_fraction", door), name("sinkage_m", door),
                                     name("tyre", door), name("inflation_bar", door), name("contact", door)),
                         door);
    r.contact = ContactDocumentText{read_file_bytes(path), path};
  } else {
    r.soil = soil.empty() ? "fertile-loam" : soil;
  }
  return r;
}

}  // namespace dutycycle
