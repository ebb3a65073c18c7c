#pragma once
// The co-simulation step as an FMI co-simulation unit (share/doc/cosim.md, "FMI units"): the
// variables, their one table, and an instance's life (parameters, initialisation, steps, state),
// independent of the FMI version; fmi2_entry.cpp and fmi3_entry.cpp give it the two C ABIs.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "dutycycle/rt/rt_step.hpp"

namespace dutycycle::fmu {

enum class Type { real, integer, string };  ///< FMI 2.0 Real, Integer, String; FMI 3.0 Float64, Int32, String
enum class Causality { parameter, input, output, independent };

/// One variable of the unit. Parameters are fixed (set before initialisation) and map onto a
/// catalog argument of dc_rt_create or a key of its options JSON (`option`); an optional
/// number's start 0 and an optional string's "" leave the key out (the library's default).
struct Variable {
  const char* name;
  Type type;
  Causality causality;
  /// The dc_rt_create options key a parameter sets (null: a catalog argument, the input's
  /// kind, or not a parameter).
  const char* option;
  const char* unit;   ///< a unit of unit_definitions(), or "" (none)
  const char* start;  ///< parameters and inputs: the start value as written in the XML
  const char* description;
};

/// The variables in value-reference order: the value reference of variables()[i] is i.
inline constexpr std::size_t variable_count = 26;
std::span<const Variable> variables();

/// The units the variables use (name, and the SI base-unit exponents as FMI writes them).
struct UnitDefinition {
  const char* name;
  const char* base;  ///< attributes of <BaseUnit>, e.g. `kg="1" m="1" s="-2"`
  double factor;     ///< to the SI base unit (deg: pi/180, bar: 1e5)
};
std::span<const UnitDefinition> unit_definitions();

/// The modelDescription.xml of the unit for FMI version 2 or 3, with `token` as its GUID or
/// instantiationToken and `model_identifier` as the binary's name.
std::string model_description(int fmi_version, const std::string& token, const std::string& model_identifier);

/// The folder of a file URI as FMI 2.0 passes fmuResourceLocation ("file:///a/b%20c/",
/// "file:/a/b", "file://localhost/a/b"): "" if it is not a local file URI.
std::string path_of_file_uri(const char* uri);

/// The FMI status values (the same numbers in FMI 2.0 and 3.0; FMI 2.0's pending is unused).
enum class Status { ok = 0, warning = 1, discard = 2, error = 3, fatal = 4 };

/// Where an importer's log messages go: the version's callback, with the instance's name.
class Log {
 public:
  virtual ~Log() = default;
  virtual void message(Status status, const char* category, const char* text) = 0;
};

/// What a unit's state holds: the step's state and every variable's value, the parameters
/// too, so that a state set into a unit of other parameters, or into one not yet initialised
/// (FMI allows SetFMUstate and DeSerializeFMUstate right after instantiation: an importer
/// restoring a saved run), makes it the unit the state was got from.
struct Snapshot {
  /// The first word: odd, so never a state's address, and never 0. A state passed where its
  /// address is due (FreeFMUstate(c, state) for FreeFMUstate(c, &state), as fmusim up to v0.0.39
  /// does) is read as this word and refused with a message, whatever the state holds.
  std::uintptr_t tag = 0x64634655u;  // "dcFU"
  RtStepState step;
  std::array<double, variable_count> reals{};
  std::array<std::int32_t, variable_count> integers{};
  std::array<std::string, variable_count> strings;
  double time_s = 0.0;
};

class Unit {
 public:
  /// `resources`: the unit's resources folder (catalog ids are looked up there).
  Unit(std::string resources, Log& log);
  ~Unit();
  Unit(const Unit&) = delete;
  Unit& operator=(const Unit&) = delete;

  Status set_real(std::uint32_t vr, double value);
  Status set_integer(std::uint32_t vr, std::int32_t value);
  Status set_string(std::uint32_t vr, const char* value);
  Status get_real(std::uint32_t vr, double& value) const;
  Status get_integer(std::uint32_t vr, std::int32_t& value) const;
  Status get_string(std::uint32_t vr, const char*& value) const;

  /// Initialisation mode begins at `start_time_s`; parameters and inputs may still be set.
  Status enter_initialization(double start_time_s);
  /// Builds the chain from the parameters (the options JSON of dc_rt_create, the library's one
  /// options path) and evaluates the first sample at the start time with the inputs set; a
  /// bad parameter is an error through the log, the unit stays uninitialised.
  Status exit_initialization();
  /// Advances to t + h with the inputs set now: the sample at t + h, its rates by backward
  /// difference to the last (as dc_rt_step). Allocates nothing.
  Status do_step(double t, double h);
  Status terminate();
  /// Back to the state after instantiation (parameters at their start values).
  Status reset();

  /// A copy of the state; the first allocates it, later ones reuse `into` (same chain).
  Status get_state(Snapshot& into) const;
  /// Continues from `from`, in any mode (the unit is then in step mode). A state of this
  /// unit's parameters is restored without allocating; one of other parameters, or set before
  /// initialisation, first builds the step from the state's parameters (as initialisation).
  Status set_state(const Snapshot& from);
  /// The state as bytes, and back: the bytes carry the parameters, so that they deserialise
  /// in any unit of this binary, initialised or not.
  Status serialize(const Snapshot& state, std::string& bytes) const;
  Status deserialize(const unsigned char* bytes, std::size_t size, Snapshot& into) const;
  /// A snapshot sized for this unit (to deserialize into); error before initialisation.
  Status new_snapshot(std::unique_ptr<Snapshot>& out) const;

  bool initialized() const { return step_ != nullptr; }
  double time_s() const { return time_s_; }
  /// Reports an error of the importer's call (wrong mode, unknown value reference, …).
  Status fail(const char* message) const;

 private:
  enum class Mode { instantiated, initialization, stepping, terminated };
  Status check_vr(std::uint32_t vr, Type type) const;
  void publish(const RtOutput& out);
  void set_start_values();
  /// The step of the given parameters (exit_initialization's, set_state's for a state of other
  /// parameters); throws the library's error for a bad one.
  std::unique_ptr<RtStep> build_step(const std::array<std::string, variable_count>& strings,
                                     const std::array<double, variable_count>& reals,
                                     const std::array<std::int32_t, variable_count>& integers) const;
  /// Whether `s` was got from a unit of this unit's parameters.
  bool same_parameters(const Snapshot& s) const;

  std::string resources_;
  Log& log_;
  Mode mode_ = Mode::instantiated;
  std::array<double, variable_count> reals_{};
  std::array<std::int32_t, variable_count> integers_{};
  std::array<std::string, variable_count> strings_;
  double time_s_ = 0.0;
  std::unique_ptr<RtStep> step_;
};

/// A Get/Set call of either FMI version over an array of value references: `f(unit, vr, i)`
/// for each in turn; the first failure ends it.
template <class F>
Status each_reference(Unit& unit, const std::uint32_t* vr, std::size_t nvr, F&& f) {
  if (nvr > 0 && !vr) return unit.fail("NULL value-reference array");
  for (std::size_t i = 0; i < nvr; ++i)
    if (Status s = f(unit, vr[i], i); s != Status::ok) return s;
  return Status::ok;
}

/// The FMU-state functions of both FMI versions over an opaque state pointer (a Snapshot the
/// binary's units made and keep a list of): getting into a non-null state overwrites it without
/// allocating; deserialising replaces *state if it is one; a pointer that is not a state (the
/// state where its address is due, say) is refused, never dereferenced as one; a unit's states
/// are freed with it. NULL arguments are errors through the unit's log (freeing a NULL state is
/// nothing).
Status get_fmu_state(Unit& unit, void** state);
Status set_fmu_state(Unit& unit, const void* state);
Status free_fmu_state(Unit& unit, void** state);
Status serialized_fmu_state_size(Unit& unit, const void* state, std::size_t* size);
Status serialize_fmu_state(Unit& unit, const void* state, unsigned char* out, std::size_t size);
Status deserialize_fmu_state(Unit& unit, const unsigned char* in, std::size_t size, void** state);

}  // namespace dutycycle::fmu
