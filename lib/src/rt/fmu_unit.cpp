#include "dutycycle/rt/fmu_unit.hpp"

#include <cmath>
#include <cstring>
#include <exception>
#include <map>
#include <mutex>
#include <new>
#include <string_view>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/version.hpp"
#include "dutycycle/io/catalog_path.hpp"
#include "dutycycle/rt/rt_options.hpp"
#include "dutycycle/rt/rt_state_bytes.hpp"

namespace dutycycle::fmu {
namespace {

constexpr Causality P = Causality::parameter, I = Causality::input, O = Causality::output;

// The one table of the unit's variables (value reference = position). The parameters that
// carry an `option` are dc_rt_create's options under the same keys (rt_options.hpp); the unit
// writes them into the options JSON and the library checks them, as for any C caller.
constexpr std::array<Variable, variable_count> table{{
    {"time", Type::real, Causality::independent, nullptr, "s", nullptr, "the simulation time"},
    {"soil", Type::string, P, nullptr, "", "fertile-loam",
     "soil: a catalog id of resources/soils or an absolute path"},
    {"tractor", Type::string, P, nullptr, "", "t4-75-4rm",
     "tractor: a catalog id of resources/tractors or an absolute path"},
    {"bench", Type::string, P, nullptr, "", "paper-platform",
     "bench: a catalog id of resources/bench or an absolute path"},
    {"model", Type::string, P, "model", "", "paper",
     "preset: paper, extended or transient (model.md section 10)"},
    {"wheel", Type::string, P, "wheel", "", "",
     "rolling or locked (extended, transient); empty: the preset's"},
    {"tyre", Type::string, P, "tyre", "", "", "tyre model option; empty: the catalog's"},
    {"inflation_bar", Type::real, P, "inflation_bar", "bar", "0",
     "tyre inflation pressure; 0: the catalog's"},
    {"wheel_load_N", Type::real, P, "wheel_load_N", "N", "0",
     "vertical load of a front wheel; 0: from the tractor"},
    {"wheel_load_fraction", Type::real, P, "wheel_load_fraction", "", "0",
     "share of the front-axle load on a wheel; 0: the preset's"},
    {"sinkage_m", Type::real, P, "sinkage_m", "m", "0", "a forced static sinkage; 0: solved"},
    {"omega_eps_deg_per_s", Type::real, P, "omega_eps_deg_per_s", "deg/s", "0",
     "direction-sign regularisation; 0: the library's"},
    {"sample_rate_hz", Type::real, P, "sample_rate_hz", "Hz", "0", "the nominal step rate; 0: the library's"},
    {"contact", Type::string, P, "contact", "", "",
     "a soil-sinkage result file (absolute path) instead of the soil; empty: none"},
    {"input_kind", Type::integer, P, nullptr, "", "0",
     "what input is: 0 the steering-wheel angle in deg, 1 the rod position in m"},
    {"input", Type::real, I, nullptr, "", "0",
     "steering-wheel angle (deg, > 0 clockwise) or rod position (m), per input_kind"},
    {"v_m_per_s", Type::real, I, nullptr, "m/s", "0",
     "vehicle speed, signed (the transient preset drives at it)"},
    {"force_N", Type::real, O, nullptr, "N", nullptr, "actuator force toward +u"},
    {"p_A_bar", Type::real, O, nullptr, "bar", nullptr,
     "set-point of the load generator's valve A (0 unless active)"},
    {"p_B_bar", Type::real, O, nullptr, "bar", nullptr,
     "set-point of the load generator's valve B (0 unless active)"},
    {"u_m", Type::real, O, nullptr, "m", nullptr, "rod position, 0 = centred"},
    {"gamma_R_deg", Type::real, O, nullptr, "deg", nullptr, "right wheel's steer angle"},
    {"gamma_L_deg", Type::real, O, nullptr, "deg", nullptr, "left wheel's steer angle"},
    {"status", Type::integer, O, nullptr, "", nullptr, "DC_RT_STATUS_* bits of dutycycle_rt.h"},
    // Added after the outputs, so that the value references above stay what they were.
    {"transient_grid", Type::string, P, "transient_grid", "", "",
     "transient: the shear field's cells, NXxNY; empty: the library's"},
    {"conventions", Type::string, P, "conventions", "", "",
     "transient: paper or scm (Chrono SCM's contact conventions, for validation against Chrono SCM only, "
     "model.md section 14); empty: the library's paper"},
}};

/// The value references the unit's code reads (positions in the table above).
enum Ref : std::uint32_t {
  time = 0,
  soil = 1,
  tractor = 2,
  bench = 3,
  contact = 13,
  input_kind = 14,
  input = 15,
  v_m_per_s = 16,
  force_N = 17,
  p_A_bar = 18,
  p_B_bar = 19,
  u_m = 20,
  gamma_R_deg = 21,
  gamma_L_deg = 22,
  status = 23
};

constexpr double deg = 0.017453292519943295;  // pi/180
constexpr std::array<UnitDefinition, 7> units{{
    {"s", R"(s="1")", 1.0},
    {"m", R"(m="1")", 1.0},
    {"m/s", R"(m="1" s="-1")", 1.0},
    {"N", R"(kg="1" m="1" s="-2")", 1.0},
    {"bar", R"(kg="1" m="-1" s="-2")", 1e5},
    {"deg", R"(rad="1")", deg},
    {"deg/s", R"(s="-1" rad="1")", deg},
}};
// Hz is s^-1: a separate name, so that a tool shows it as written.
constexpr UnitDefinition hertz{"Hz", R"(s="-1")", 1.0};

std::string xml_escape(const char* text) {
  std::string out;
  for (const char* c = text; *c; ++c) {
    switch (*c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += *c;
    }
  }
  return out;
}

const char* causality_name(Causality c) {
  switch (c) {
    case Causality::parameter: return "parameter";
    case Causality::input: return "input";
    case Causality::output: return "output";
    case Causality::independent: return "independent";
  }
  return "";
}

/// fixed for parameters; continuous for the time and real inputs and outputs; discrete for an
/// integer output (FMI: an Integer cannot be continuous).
const char* variability_of(const Variable& v) {
  if (v.causality == Causality::parameter) return "fixed";
  return v.type == Type::integer ? "discrete" : "continuous";
}

std::string unit_definitions_xml() {
  std::string out = "  <UnitDefinitions>\n";
  const auto unit = [&](const UnitDefinition& u) {
    out += fmt::format("    <Unit name=\"{}\"><BaseUnit {}{}/></Unit>\n", xml_escape(u.name), u.base,
                       u.factor == 1.0 ? std::string() : fmt::format(" factor=\"{:.17g}\"", u.factor));
  };
  for (const UnitDefinition& u : units) unit(u);
  unit(hertz);
  return out + "  </UnitDefinitions>\n";
}

void log_current_exception(Log& log) {
  try {
    throw;
  } catch (const ParameterError& e) {
    log.message(Status::error, "logStatusError", fmt::format("{}: {}", e.parameter(), e.what()).c_str());
  } catch (const std::bad_alloc&) {
    log.message(Status::error, "logStatusError", "out of memory");
  } catch (const std::exception& e) {
    log.message(Status::error, "logStatusError", e.what());
  } catch (...) {
    log.message(Status::error, "logStatusError", "unknown exception");
  }
}

/// The names the code reads by position: a reordered table fails at compile time.
constexpr bool named(std::uint32_t vr, const char* name) { return std::string_view(table[vr].name) == name; }
static_assert(named(Ref::time, "time") && named(Ref::soil, "soil") && named(Ref::tractor, "tractor") &&
              named(Ref::bench, "bench") && named(Ref::contact, "contact") &&
              named(Ref::input_kind, "input_kind") && named(Ref::input, "input") &&
              named(Ref::v_m_per_s, "v_m_per_s") && named(Ref::force_N, "force_N") &&
              named(Ref::p_A_bar, "p_A_bar") && named(Ref::p_B_bar, "p_B_bar") && named(Ref::u_m, "u_m") &&
              named(Ref::gamma_R_deg, "gamma_R_deg") && named(Ref::gamma_L_deg, "gamma_L_deg") &&
              named(Ref::status, "status"));

}  // namespace

std::span<const Variable> variables() { return table; }

std::span<const UnitDefinition> unit_definitions() { return units; }

std::string model_description(int fmi_version, const std::string& token,
                              const std::string& model_identifier) {
  const bool v3 = fmi_version == 3;
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += fmt::format(
      "<fmiModelDescription fmiVersion=\"{}\" modelName=\"dutycycle\" {}=\"{}\"\n"
      "  description=\"Steering-cylinder load of a tractor's front axle, one sample per step (dutycycle {}, "
      "share/doc/cosim.md)\"\n"
      "  generationTool=\"dutycycle {}\" version=\"{}\" variableNamingConvention=\"flat\"{}>\n",
      v3 ? "3.0" : "2.0", v3 ? "instantiationToken" : "guid", token, version, version, version,
      v3 ? "" : " numberOfEventIndicators=\"0\"");
  if (v3)
    x += fmt::format(
        "  <CoSimulation modelIdentifier=\"{}\" canHandleVariableCommunicationStepSize=\"true\"\n"
        "    canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" "
        "providesDirectionalDerivatives=\"false\"\n"
        "    providesAdjointDerivatives=\"false\" hasEventMode=\"false\" "
        "providesIntermediateUpdate=\"false\"/>\n",
        model_identifier);
  else
    x += fmt::format(
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\"\n"
        "    canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" "
        "maxOutputDerivativeOrder=\"0\"\n"
        "    canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\"\n"
        "    canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" "
        "canSerializeFMUstate=\"true\"\n"
        "    providesDirectionalDerivative=\"false\"/>\n",
        model_identifier);
  x += unit_definitions_xml();
  x += "  <LogCategories>\n    <Category name=\"logStatusError\" description=\"a call that failed, and "
       "why\"/>\n"
       "  </LogCategories>\n";
  x += "  <DefaultExperiment startTime=\"0\" stepSize=\"0.001\"/>\n";
  x += "  <ModelVariables>\n";
  for (std::size_t vr = 0; vr < table.size(); ++vr) {
    const Variable& v = table[vr];
    if (v3) x += fmt::format("    <!-- index {} -->\n", vr + 1);
    const std::string common = fmt::format(
        "name=\"{}\" valueReference=\"{}\" causality=\"{}\" variability=\"{}\"{} description=\"{}\"", v.name,
        vr, causality_name(v.causality), variability_of(v),
        v.causality == Causality::output ? " initial=\"calculated\"" : "", xml_escape(v.description));
    const std::string unit = *v.unit ? fmt::format(" unit=\"{}\"", xml_escape(v.unit)) : "";
    if (v3) {
      const char* element = v.type == Type::real ? "Float64" : v.type == Type::integer ? "Int32" : "String";
      if (v.type == Type::string)
        x += fmt::format("    <{} {}><Start value=\"{}\"/></{}>\n", element, common, xml_escape(v.start),
                         element);
      else
        x += fmt::format("    <{} {}{}{}/>\n", element, common, unit,
                         v.start ? fmt::format(" start=\"{}\"", v.start) : "");
    } else {
      const char* element = v.type == Type::real ? "Real" : v.type == Type::integer ? "Integer" : "String";
      x += fmt::format("    <ScalarVariable {}>\n      <{}{}{}/>\n    </ScalarVariable>\n", common, element,
                       unit, v.start ? fmt::format(" start=\"{}\"", xml_escape(v.start)) : "");
    }
  }
  x += "  </ModelVariables>\n  <ModelStructure>\n";
  // Every output depends on the inputs and the parameters only (no internal state is exposed).
  if (v3) {
    for (std::size_t vr = 0; vr < table.size(); ++vr)
      if (table[vr].causality == Causality::output)
        x += fmt::format("    <Output valueReference=\"{}\"/>\n", vr);
    for (std::size_t vr = 0; vr < table.size(); ++vr)
      if (table[vr].causality == Causality::output)
        x += fmt::format("    <InitialUnknown valueReference=\"{}\"/>\n", vr);
  } else {
    x += "    <Outputs>\n";
    for (std::size_t vr = 0; vr < table.size(); ++vr)
      if (table[vr].causality == Causality::output)
        x += fmt::format("      <Unknown index=\"{}\"/>\n", vr + 1);
    x += "    </Outputs>\n    <InitialUnknowns>\n";
    for (std::size_t vr = 0; vr < table.size(); ++vr)
      if (table[vr].causality == Causality::output)
        x += fmt::format("      <Unknown index=\"{}\"/>\n", vr + 1);
    x += "    </InitialUnknowns>\n";
  }
  x += "  </ModelStructure>\n</fmiModelDescription>\n";
  return x;
}

std::string path_of_file_uri(const char* uri) {
  if (!uri) return {};
  std::string_view u(uri);
  if (!u.starts_with("file:")) return {};
  u.remove_prefix(5);
  if (u.starts_with("//")) {  // an authority: empty or localhost only
    u.remove_prefix(2);
    if (u.starts_with("localhost")) u.remove_prefix(9);
    if (!u.starts_with("/")) return {};
  }
  if (!u.starts_with("/")) return {};
  std::string path;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto hex = [](char c) {
      return c >= '0' && c <= '9'                     ? c - '0'
             : (c | 0x20) >= 'a' && (c | 0x20) <= 'f' ? (c | 0x20) - 'a' + 10
                                                      : -1;
    };
    if (u[i] == '%' && i + 2 < u.size() + 0 && hex(u[i + 1]) >= 0 && hex(u[i + 2]) >= 0) {
      path += static_cast<char>(hex(u[i + 1]) * 16 + hex(u[i + 2]));
      i += 2;
    } else {
      path += u[i];
    }
  }
  return path;
}

Unit::Unit(std::string resources, Log& log) : resources_(std::move(resources)), log_(log) {
  set_start_values();
}

namespace {

// The FMU states the units of this binary made (got or deserialised), each with the unit that
// made it: an importer's pointer is used as a state only if it is one of them (a wrong pointer,
// such as the state passed where its address is due, is refused with a message instead of
// being dereferenced as one), and a unit's states are freed with it (FMI: FreeInstance frees
// what the interface allocated). Looking a state up allocates nothing.
struct StateRegistry {
  std::mutex mutex;
  std::map<const void*, const Unit*> owner;
};

StateRegistry& registry() {
  static StateRegistry r;
  return r;
}

bool registered(const void* state) {
  std::lock_guard<std::mutex> lock(registry().mutex);
  return registry().owner.count(state) != 0;
}

/// Registers a new state of `unit` and hands it to the importer.
Status hand_over(Unit& unit, std::unique_ptr<Snapshot>& fresh, void** into) {
  try {
    std::lock_guard<std::mutex> lock(registry().mutex);
    registry().owner.emplace(fresh.get(), &unit);
  } catch (const std::exception&) {
    return unit.fail("out of memory for a new FMU state");
  }
  *into = fresh.release();
  return Status::ok;
}

void forget(const void* state) {
  {
    std::lock_guard<std::mutex> lock(registry().mutex);
    registry().owner.erase(state);
  }
  delete static_cast<const Snapshot*>(state);
}

}  // namespace

Unit::~Unit() {
  std::lock_guard<std::mutex> lock(registry().mutex);
  auto& owner = registry().owner;
  for (auto it = owner.begin(); it != owner.end();) {
    if (it->second == this) {
      delete static_cast<const Snapshot*>(it->first);
      it = owner.erase(it);
    } else {
      ++it;
    }
  }
}

void Unit::set_start_values() {
  for (std::size_t vr = 0; vr < table.size(); ++vr) {
    const Variable& v = table[vr];
    reals_[vr] = 0.0;
    integers_[vr] = 0;
    strings_[vr].clear();
    if (!v.start) continue;
    if (v.type == Type::real) reals_[vr] = std::strtod(v.start, nullptr);
    if (v.type == Type::integer) integers_[vr] = static_cast<std::int32_t>(std::strtol(v.start, nullptr, 10));
    if (v.type == Type::string) strings_[vr] = v.start;
  }
}

Status Unit::fail(const char* message) const {
  log_.message(Status::error, "logStatusError", message);
  return Status::error;
}

Status Unit::check_vr(std::uint32_t vr, Type type) const {
  if (vr >= table.size() || table[vr].type != type) {
    char message[96];
    std::snprintf(message, sizeof message, "value reference %u: no %s variable", static_cast<unsigned>(vr),
                  type == Type::real      ? "real"
                  : type == Type::integer ? "integer"
                                          : "string");
    return fail(message);
  }
  return Status::ok;
}

Status Unit::set_real(std::uint32_t vr, double value) {
  if (check_vr(vr, Type::real) != Status::ok) return Status::error;
  const Variable& v = table[vr];
  if (v.causality == Causality::output || v.causality == Causality::independent)
    return fail(fmt::format("{}: an {} cannot be set", v.name, causality_name(v.causality)).c_str());
  if (v.causality == Causality::parameter && mode_ != Mode::instantiated && mode_ != Mode::initialization)
    return fail(fmt::format("{}: a fixed parameter is set before initialisation ends", v.name).c_str());
  if (mode_ == Mode::terminated) return fail("the unit is terminated");
  reals_[vr] = value;  // an input: checked by the step (NaN, range: an input error, fail-safe outputs)
  return Status::ok;
}

Status Unit::set_integer(std::uint32_t vr, std::int32_t value) {
  if (check_vr(vr, Type::integer) != Status::ok) return Status::error;
  const Variable& v = table[vr];
  if (v.causality != Causality::parameter)
    return fail(fmt::format("{}: an {} cannot be set", v.name, causality_name(v.causality)).c_str());
  if (mode_ != Mode::instantiated && mode_ != Mode::initialization)
    return fail(fmt::format("{}: a fixed parameter is set before initialisation ends", v.name).c_str());
  integers_[vr] = value;
  return Status::ok;
}

Status Unit::set_string(std::uint32_t vr, const char* value) {
  if (check_vr(vr, Type::string) != Status::ok) return Status::error;
  const Variable& v = table[vr];
  if (mode_ != Mode::instantiated && mode_ != Mode::initialization)
    return fail(fmt::format("{}: a fixed parameter is set before initialisation ends", v.name).c_str());
  if (!value) return fail(fmt::format("{}: NULL string", v.name).c_str());
  strings_[vr] = value;
  return Status::ok;
}

Status Unit::get_real(std::uint32_t vr, double& value) const {
  if (check_vr(vr, Type::real) != Status::ok) return Status::error;
  value = vr == Ref::time ? time_s_ : reals_[vr];
  return Status::ok;
}

Status Unit::get_integer(std::uint32_t vr, std::int32_t& value) const {
  if (check_vr(vr, Type::integer) != Status::ok) return Status::error;
  value = integers_[vr];
  return Status::ok;
}

Status Unit::get_string(std::uint32_t vr, const char*& value) const {
  if (check_vr(vr, Type::string) != Status::ok) return Status::error;
  value = strings_[vr].c_str();
  return Status::ok;
}

Status Unit::enter_initialization(double start_time_s) {
  if (mode_ != Mode::instantiated) return fail("initialisation entered twice (or after it ended)");
  if (!std::isfinite(start_time_s)) return fail("the start time is not a finite number");
  time_s_ = start_time_s;
  mode_ = Mode::initialization;
  return Status::ok;
}

std::unique_ptr<RtStep> Unit::build_step(const std::array<std::string, variable_count>& strings,
                                         const std::array<double, variable_count>& reals,
                                         const std::array<std::int32_t, variable_count>& integers) const {
  // The catalogs: an id is looked up in the unit's resources, an absolute path used as it is;
  // anything else would depend on the importer's working directory.
  const auto catalog = [&](std::uint32_t vr, const char* kind) -> std::string {
    const std::string& given = strings[vr];
    if (given.empty() && vr == Ref::soil && !strings[Ref::contact].empty())
      return "";  // the contact replaces it
    if (!given.empty() && given.front() == '/') return given;
    if (given.empty() || given.find('/') != std::string::npos)
      throw_parameter(
          table[vr].name,
          fmt::format("\"{}\": expected a catalog id of resources/{} or an absolute path", given, kind));
    return resolve_catalog_id(given, kind, resources_);
  };
  const std::string soil_path = catalog(Ref::soil, "soils");
  const std::string tractor_path = catalog(Ref::tractor, "tractors");
  const std::string bench_path = catalog(Ref::bench, "bench");
  // The options: each parameter that names a key and is given (a non-empty string, a
  // non-zero number) goes into the JSON under that key.
  nlohmann::ordered_json options = nlohmann::ordered_json::object();
  for (std::size_t vr = 0; vr < table.size(); ++vr) {
    const Variable& v = table[vr];
    if (!v.option) continue;
    if (v.type == Type::string && !strings[vr].empty()) options[v.option] = strings[vr];
    if (v.type == Type::real && reals[vr] != 0.0) {
      if (!std::isfinite(reals[vr]))
        throw_parameter(v.name, fmt::format("{}: expected a finite number", reals[vr]));
      options[v.option] = reals[vr];
    }
  }
  if (integers[Ref::input_kind] != 0 && integers[Ref::input_kind] != 1)
    throw_parameter("input_kind", fmt::format("{}: expected 0 (wheel angle, deg) or 1 (rod position, m)",
                                              integers[Ref::input_kind]));
  const std::string json = options.dump();
  return std::make_unique<RtStep>(rt_request(soil_path.empty() ? nullptr : soil_path.c_str(),
                                             tractor_path.c_str(), bench_path.c_str(), json.c_str()));
}

bool Unit::same_parameters(const Snapshot& s) const {
  for (std::size_t vr = 0; vr < table.size(); ++vr) {
    if (table[vr].causality != Causality::parameter) continue;
    // Bit for bit: a state's parameters are copies of a unit's, never computed.
    if (std::memcmp(&s.reals[vr], &reals_[vr], sizeof(double)) != 0 || s.integers[vr] != integers_[vr] ||
        s.strings[vr] != strings_[vr])
      return false;
  }
  return true;
}

Status Unit::exit_initialization() {
  if (mode_ != Mode::initialization) return fail("initialisation ended without having begun");
  try {
    step_ = build_step(strings_, reals_, integers_);
  } catch (...) {
    step_.reset();
    log_current_exception(log_);
    return Status::error;
  }
  mode_ = Mode::stepping;
  const RtOutput out =
      step_->step({time_s_, reals_[Ref::input], static_cast<RtInputKind>(integers_[Ref::input_kind]),
                   reals_[Ref::v_m_per_s]});
  publish(out);
  return Status::ok;
}

void Unit::publish(const RtOutput& out) {
  reals_[Ref::force_N] = out.force_N;
  reals_[Ref::p_A_bar] = out.p_A_bar;
  reals_[Ref::p_B_bar] = out.p_B_bar;
  // An input error's outputs are all 0 (fail-safe), the rod's and wheels' too.
  reals_[Ref::u_m] = out.u_m;
  reals_[Ref::gamma_R_deg] = out.gamma_R_deg;
  reals_[Ref::gamma_L_deg] = out.gamma_L_deg;
  integers_[Ref::status] = static_cast<std::int32_t>(out.status);
}

Status Unit::do_step(double t, double h) {
  if (mode_ != Mode::stepping) return fail("DoStep outside step mode (initialise the unit first)");
  if (!(h > 0.0) || !std::isfinite(h)) return fail("DoStep: the step size must be a positive number");
  // The communication point must be where the last step ended (to rounding of its sum).
  if (!(std::abs(t - time_s_) <= 1e-9 * std::max(1.0, std::abs(time_s_))))
    return fail("DoStep: t is not the unit's time");
  const double next = t + h;
  const RtOutput out =
      step_->step({next, reals_[Ref::input], static_cast<RtInputKind>(integers_[Ref::input_kind]),
                   reals_[Ref::v_m_per_s]});
  publish(out);
  time_s_ = next;
  return Status::ok;
}

Status Unit::terminate() {
  if (mode_ != Mode::stepping) return fail("Terminate outside step mode");
  mode_ = Mode::terminated;
  return Status::ok;
}

Status Unit::reset() {
  step_.reset();
  set_start_values();
  time_s_ = 0.0;
  mode_ = Mode::instantiated;
  return Status::ok;
}

Status Unit::get_state(Snapshot& into) const {
  if (!step_) return fail("the state exists once initialisation has ended");
  step_->save(into.step);
  into.reals = reals_;
  into.integers = integers_;
  into.strings = strings_;  // into the same state again: the same lengths, no allocation
  into.time_s = time_s_;
  return Status::ok;
}

Status Unit::set_state(const Snapshot& from) {
  if (!step_ || !same_parameters(from)) {
    // Before initialisation, or a state of other parameters: the step the state's parameters
    // make (reading the catalogs, allocating), as initialisation would build it.
    std::unique_ptr<RtStep> built;
    try {
      built = build_step(from.strings, from.reals, from.integers);
      if (!built->fits(from.step)) return fail("the state does not fit the step its own parameters make");
      strings_ = from.strings;
    } catch (...) {
      log_current_exception(log_);
      return Status::error;
    }
    step_ = std::move(built);
  } else if (!step_->fits(from.step)) {
    return fail("the state is of a unit with another preset or grid");
  }
  step_->restore(from.step);
  reals_ = from.reals;
  integers_ = from.integers;
  time_s_ = from.time_s;
  mode_ = Mode::stepping;  // from any mode: the state is of a unit in step mode
  return Status::ok;
}

// The serialised state: "dcFU", a format number, the variables' values (reals, integers, the
// time, each string as its length and bytes), then the step's state (rt_state_bytes).
namespace {
constexpr std::uint32_t unit_state_magic = 0x55464364u;  // "dcFU"
constexpr std::uint32_t unit_state_format = 2;
}  // namespace

Status Unit::serialize(const Snapshot& state, std::string& bytes) const {
  try {
    const auto raw = [&](const void* p, std::size_t n) { bytes.append(static_cast<const char*>(p), n); };
    bytes.clear();
    raw(&unit_state_magic, sizeof unit_state_magic);
    raw(&unit_state_format, sizeof unit_state_format);
    raw(state.reals.data(), sizeof state.reals);
    raw(state.integers.data(), sizeof state.integers);
    raw(&state.time_s, sizeof state.time_s);
    for (const std::string& text : state.strings) {
      const auto n = static_cast<std::uint32_t>(text.size());
      raw(&n, sizeof n);
      raw(text.data(), text.size());
    }
    const std::vector<unsigned char> step = rt_state_bytes(state.step);
    raw(step.data(), step.size());
  } catch (...) {
    log_current_exception(log_);
    return Status::error;
  }
  return Status::ok;
}

Status Unit::deserialize(const unsigned char* bytes, std::size_t size, Snapshot& into) const {
  if (!bytes) return fail("the serialised state is NULL");
  std::size_t at = 0;
  const auto read = [&](void* p, std::size_t n) {
    if (n > size - at) return false;
    std::memcpy(p, bytes + at, n);
    at += n;
    return true;
  };
  std::uint32_t magic = 0, format = 0;
  if (!read(&magic, sizeof magic) || !read(&format, sizeof format) || magic != unit_state_magic ||
      format != unit_state_format)
    return fail("the serialised state is not one of this unit's format");
  Snapshot read_into;
  if (!read(read_into.reals.data(), sizeof read_into.reals) ||
      !read(read_into.integers.data(), sizeof read_into.integers) ||
      !read(&read_into.time_s, sizeof read_into.time_s))
    return fail("the serialised state is too short");
  try {
    for (std::string& text : read_into.strings) {
      std::uint32_t n = 0;
      if (!read(&n, sizeof n) || n > size - at) return fail("the serialised state is too short");
      text.assign(reinterpret_cast<const char*>(bytes + at), n);
      at += n;
    }
    // The step's state has the sizes of the step its parameters make: this unit's, or (other
    // parameters, not initialised) a step built from them.
    if (step_ && same_parameters(read_into))
      step_->save(read_into.step);
    else
      build_step(read_into.strings, read_into.reals, read_into.integers)->save(read_into.step);
    rt_state_from_bytes(bytes + at, size - at, read_into.step);
  } catch (...) {
    log_current_exception(log_);
    return Status::error;
  }
  into = std::move(read_into);
  return Status::ok;
}

Status Unit::new_snapshot(std::unique_ptr<Snapshot>& out) const {
  if (!step_) return fail("the state exists once initialisation has ended");
  try {
    out = std::make_unique<Snapshot>();
    step_->save(out->step);
  } catch (...) {
    log_current_exception(log_);
    return Status::error;
  }
  return Status::ok;
}

Status get_fmu_state(Unit& unit, void** state) {
  if (!state) return unit.fail("GetFMUstate: NULL argument");
  if (*state) {  // into a state got before: overwritten without allocating
    if (!registered(*state))
      return unit.fail("GetFMUstate: *FMUstate is neither NULL nor a state of this unit");
    return unit.get_state(*static_cast<Snapshot*>(*state));
  }
  std::unique_ptr<Snapshot> fresh;
  if (Status s = unit.new_snapshot(fresh); s != Status::ok) return s;
  if (Status s = unit.get_state(*fresh); s != Status::ok) return s;
  return hand_over(unit, fresh, state);
}

Status set_fmu_state(Unit& unit, const void* state) {
  if (!state) return unit.fail("SetFMUstate: NULL state");
  if (!registered(state)) return unit.fail("SetFMUstate: not a state of this unit (got or deserialised)");
  return unit.set_state(*static_cast<const Snapshot*>(state));
}

Status free_fmu_state(Unit& unit, void** state) {
  if (!state) return unit.fail("FreeFMUstate: NULL argument");
  if (!*state) return Status::ok;  // nothing to free
  if (!registered(*state))
    return unit.fail("FreeFMUstate: *FMUstate is not a state of this unit (the state's address is due)");
  forget(*state);
  *state = nullptr;
  return Status::ok;
}

Status serialized_fmu_state_size(Unit& unit, const void* state, std::size_t* size) {
  if (!state || !size) return unit.fail("SerializedFMUstateSize: NULL argument");
  if (!registered(state)) return unit.fail("SerializedFMUstateSize: not a state of this unit");
  std::string bytes;
  if (Status s = unit.serialize(*static_cast<const Snapshot*>(state), bytes); s != Status::ok) return s;
  *size = bytes.size();
  return Status::ok;
}

Status serialize_fmu_state(Unit& unit, const void* state, unsigned char* out, std::size_t size) {
  if (!state || !out) return unit.fail("SerializeFMUstate: NULL argument");
  if (!registered(state)) return unit.fail("SerializeFMUstate: not a state of this unit");
  std::string bytes;
  if (Status s = unit.serialize(*static_cast<const Snapshot*>(state), bytes); s != Status::ok) return s;
  if (size != bytes.size()) return unit.fail("SerializeFMUstate: the size is not SerializedFMUstateSize's");
  std::memcpy(out, bytes.data(), size);
  return Status::ok;
}

Status deserialize_fmu_state(Unit& unit, const unsigned char* in, std::size_t size, void** state) {
  if (!in || !state) return unit.fail("DeSerializeFMUstate: NULL argument");
  std::unique_ptr<Snapshot> fresh;
  try {
    fresh = std::make_unique<Snapshot>();
  } catch (const std::bad_alloc&) {
    return unit.fail("DeSerializeFMUstate: out of memory");
  }
  if (Status s = unit.deserialize(in, size, *fresh); s != Status::ok) return s;
  // A state of this unit's in *state is replaced; any other value is not ours to free.
  if (*state && registered(*state)) forget(*state);
  return hand_over(unit, fresh, state);
}

}  // namespace dutycycle::fmu
