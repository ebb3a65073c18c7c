// The unit's FMI 3.0 co-simulation interface (FMI 3.0.1, chapters 2 and 4): the functions and
// types as the standard's text defines them, declared here (the standard's headers are not a
// Debian package), over fmu::Unit. Every function of the standard's C API exists, as an FMU
// must export them all; those of other interface types (model exchange, scheduled execution)
// and features the unit does not declare (clocks, binaries, derivatives, event mode,
// configuration mode) return fmi3Error with a message.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <string>

#include "dutycycle/rt/fmu_unit.hpp"

#define FMI3_EXPORT extern "C" __attribute__((visibility("default")))

using fmi3Instance = void*;
using fmi3InstanceEnvironment = void*;
using fmi3FMUState = void*;
using fmi3ValueReference = std::uint32_t;
using fmi3Float32 = float;
using fmi3Float64 = double;
using fmi3Int8 = std::int8_t;
using fmi3UInt8 = std::uint8_t;
using fmi3Int16 = std::int16_t;
using fmi3UInt16 = std::uint16_t;
using fmi3Int32 = std::int32_t;
using fmi3UInt32 = std::uint32_t;
using fmi3Int64 = std::int64_t;
using fmi3UInt64 = std::uint64_t;
using fmi3Boolean = bool;
using fmi3Char = char;
using fmi3String = const fmi3Char*;
using fmi3Byte = std::uint8_t;
using fmi3Binary = const fmi3Byte*;
using fmi3Clock = bool;

enum fmi3Status { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal };
enum fmi3DependencyKind {
  fmi3Independent,
  fmi3Constant,
  fmi3Fixed,
  fmi3Tunable,
  fmi3Discrete,
  fmi3Dependent
};
enum fmi3IntervalQualifier { fmi3IntervalNotYetKnown, fmi3IntervalUnchanged, fmi3IntervalChanged };

using fmi3LogMessageCallback = void (*)(fmi3InstanceEnvironment, fmi3Status, fmi3String category,
                                        fmi3String message);
using fmi3IntermediateUpdateCallback = void (*)(fmi3InstanceEnvironment, fmi3Float64, fmi3Boolean,
                                                fmi3Boolean, fmi3Boolean, fmi3Boolean, fmi3Boolean*,
                                                fmi3Float64*);
using fmi3ClockUpdateCallback = void (*)(fmi3InstanceEnvironment);
using fmi3LockPreemptionCallback = void (*)();
using fmi3UnlockPreemptionCallback = void (*)();

#ifndef DUTYCYCLE_FMU_TOKEN
#error "DUTYCYCLE_FMU_TOKEN: the unit's instantiationToken, the same as in its modelDescription.xml"
#endif

namespace {

using dutycycle::fmu::Status;

struct Instance final : dutycycle::fmu::Log {
  Instance(fmi3InstanceEnvironment environment, fmi3LogMessageCallback log, std::string resources)
      : environment(environment), log(log), unit(std::move(resources), *this) {}
  void message(Status status, const char* category, const char* text) override {
    if (log) log(environment, static_cast<fmi3Status>(status), category, text);
  }
  fmi3InstanceEnvironment environment;
  fmi3LogMessageCallback log;
  dutycycle::fmu::Unit unit;
};

fmi3Status status(Status s) { return static_cast<fmi3Status>(s); }

Instance* instance(fmi3Instance c) { return static_cast<Instance*>(c); }

/// fmi3Get*/fmi3Set* over arrays: the unit's variables are scalars, one value per reference.
template <class F>
fmi3Status each(fmi3Instance c, const fmi3ValueReference vr[], std::size_t nvr, std::size_t nvalues, F&& f) {
  if (!c) return fmi3Error;
  if (nvalues != nvr)
    return status(
        instance(c)->unit.fail("the unit's variables are scalars: nValues must be nValueReferences"));
  return status(dutycycle::fmu::each_reference(instance(c)->unit, vr, nvr, f));
}

fmi3Status unsupported(fmi3Instance c, const char* what) {
  if (!c) return fmi3Error;
  return status(instance(c)->unit.fail(what));
}

}  // namespace

FMI3_EXPORT const char* dutycycle_fmu_instantiation_token(void) { return DUTYCYCLE_FMU_TOKEN; }

FMI3_EXPORT const char* fmi3GetVersion(void) { return "3.0"; }

FMI3_EXPORT fmi3Status fmi3SetDebugLogging(fmi3Instance c, fmi3Boolean, std::size_t, const fmi3String[]) {
  return c ? fmi3OK : fmi3Error;  // errors are always logged (the one category)
}

FMI3_EXPORT fmi3Instance fmi3InstantiateCoSimulation(
    fmi3String name, fmi3String token, fmi3String resource_path, fmi3Boolean, fmi3Boolean,
    fmi3Boolean event_mode_used, fmi3Boolean, const fmi3ValueReference[], std::size_t,
    fmi3InstanceEnvironment environment, fmi3LogMessageCallback log, fmi3IntermediateUpdateCallback) {
  const auto refuse = [&](const char* message) -> fmi3Instance {
    if (log) log(environment, fmi3Error, "logStatusError", message);
    return nullptr;
  };
  if (!name || !*name) return refuse("fmi3InstantiateCoSimulation: the instance name is empty");
  if (!token || std::strcmp(token, DUTYCYCLE_FMU_TOKEN) != 0)
    return refuse(
        "fmi3InstantiateCoSimulation: the instantiationToken is not this unit's (" DUTYCYCLE_FMU_TOKEN ")");
  if (event_mode_used)
    return refuse("fmi3InstantiateCoSimulation: the unit has no event mode (hasEventMode=false)");
  // FMI 3.0: an absolute path to the resources folder, with a trailing separator.
  if (!resource_path || resource_path[0] != '/')
    return refuse("fmi3InstantiateCoSimulation: resourcePath is not an absolute path");
  try {
    return new Instance(environment, log, resource_path);
  } catch (const std::bad_alloc&) {
    return refuse("fmi3InstantiateCoSimulation: out of memory");
  }
}

FMI3_EXPORT fmi3Instance fmi3InstantiateModelExchange(fmi3String, fmi3String, fmi3String, fmi3Boolean,
                                                      fmi3Boolean, fmi3InstanceEnvironment environment,
                                                      fmi3LogMessageCallback log) {
  if (log)
    log(environment, fmi3Error, "logStatusError", "fmi3InstantiateModelExchange: a co-simulation unit only");
  return nullptr;
}

FMI3_EXPORT fmi3Instance fmi3InstantiateScheduledExecution(fmi3String, fmi3String, fmi3String, fmi3Boolean,
                                                           fmi3Boolean, fmi3InstanceEnvironment environment,
                                                           fmi3LogMessageCallback log,
                                                           fmi3ClockUpdateCallback,
                                                           fmi3LockPreemptionCallback,
                                                           fmi3UnlockPreemptionCallback) {
  if (log)
    log(environment, fmi3Error, "logStatusError",
        "fmi3InstantiateScheduledExecution: a co-simulation unit only");
  return nullptr;
}

FMI3_EXPORT void fmi3FreeInstance(fmi3Instance c) { delete instance(c); }

FMI3_EXPORT fmi3Status fmi3EnterInitializationMode(fmi3Instance c, fmi3Boolean, fmi3Float64,
                                                   fmi3Float64 start, fmi3Boolean, fmi3Float64) {
  return c ? status(instance(c)->unit.enter_initialization(start)) : fmi3Error;
}
FMI3_EXPORT fmi3Status fmi3ExitInitializationMode(fmi3Instance c) {
  // Without event mode the unit goes on to step mode (FMI 3.0 §4.2.2).
  return c ? status(instance(c)->unit.exit_initialization()) : fmi3Error;
}
FMI3_EXPORT fmi3Status fmi3EnterEventMode(fmi3Instance c) {
  return unsupported(c, "fmi3EnterEventMode: the unit has no event mode");
}
FMI3_EXPORT fmi3Status fmi3Terminate(fmi3Instance c) {
  return c ? status(instance(c)->unit.terminate()) : fmi3Error;
}
FMI3_EXPORT fmi3Status fmi3Reset(fmi3Instance c) { return c ? status(instance(c)->unit.reset()) : fmi3Error; }

FMI3_EXPORT fmi3Status fmi3GetFloat64(fmi3Instance c, const fmi3ValueReference vr[], std::size_t nvr,
                                      fmi3Float64 values[], std::size_t n) {
  return each(c, vr, nvr, n,
              [&](auto& u, fmi3ValueReference r, std::size_t i) { return u.get_real(r, values[i]); });
}
FMI3_EXPORT fmi3Status fmi3GetInt32(fmi3Instance c, const fmi3ValueReference vr[], std::size_t nvr,
                                    fmi3Int32 values[], std::size_t n) {
  return each(c, vr, nvr, n,
              [&](auto& u, fmi3ValueReference r, std::size_t i) { return u.get_integer(r, values[i]); });
}
FMI3_EXPORT fmi3Status fmi3GetString(fmi3Instance c, const fmi3ValueReference vr[], std::size_t nvr,
                                     fmi3String values[], std::size_t n) {
  return each(c, vr, nvr, n,
              [&](auto& u, fmi3ValueReference r, std::size_t i) { return u.get_string(r, values[i]); });
}
FMI3_EXPORT fmi3Status fmi3SetFloat64(fmi3Instance c, const fmi3ValueReference vr[], std::size_t nvr,
                                      const fmi3Float64 values[], std::size_t n) {
  return each(c, vr, nvr, n,
              [&](auto& u, fmi3ValueReference r, std::size_t i) { return u.set_real(r, values[i]); });
}
FMI3_EXPORT fmi3Status fmi3SetInt32(fmi3Instance c, const fmi3ValueReference vr[], std::size_t nvr,
                                    const fmi3Int32 values[], std::size_t n) {
  return each(c, vr, nvr, n,
              [&](auto& u, fmi3ValueReference r, std::size_t i) { return u.set_integer(r, values[i]); });
}
FMI3_EXPORT fmi3Status fmi3SetString(fmi3Instance c, const fmi3ValueReference vr[], std::size_t nvr,
                                     const fmi3String values[], std::size_t n) {
  return each(c, vr, nvr, n,
              [&](auto& u, fmi3ValueReference r, std::size_t i) { return u.set_string(r, values[i]); });
}

// The types the unit has no variable of: an empty call succeeds, any value reference is an error.
#define DC_FMI3_NO_VARIABLES(Type, CType)                                                                    \
  FMI3_EXPORT fmi3Status fmi3Get##Type(fmi3Instance c, const fmi3ValueReference[], std::size_t nvr, CType[], \
                                       std::size_t) {                                                        \
    return nvr == 0 && c ? fmi3OK : unsupported(c, "fmi3Get" #Type ": the unit has no " #Type " variable");  \
  }                                                                                                          \
  FMI3_EXPORT fmi3Status fmi3Set##Type(fmi3Instance c, const fmi3ValueReference[], std::size_t nvr,          \
                                       const CType[], std::size_t) {                                         \
    return nvr == 0 && c ? fmi3OK : unsupported(c, "fmi3Set" #Type ": the unit has no " #Type " variable");  \
  }
DC_FMI3_NO_VARIABLES(Float32, fmi3Float32)
DC_FMI3_NO_VARIABLES(Int8, fmi3Int8)
DC_FMI3_NO_VARIABLES(UInt8, fmi3UInt8)
DC_FMI3_NO_VARIABLES(Int16, fmi3Int16)
DC_FMI3_NO_VARIABLES(UInt16, fmi3UInt16)
DC_FMI3_NO_VARIABLES(UInt32, fmi3UInt32)
DC_FMI3_NO_VARIABLES(Int64, fmi3Int64)
DC_FMI3_NO_VARIABLES(UInt64, fmi3UInt64)
DC_FMI3_NO_VARIABLES(Boolean, fmi3Boolean)
#undef DC_FMI3_NO_VARIABLES

FMI3_EXPORT fmi3Status fmi3GetBinary(fmi3Instance c, const fmi3ValueReference[], std::size_t nvr,
                                     std::size_t[], fmi3Binary[], std::size_t) {
  return nvr == 0 && c ? fmi3OK : unsupported(c, "fmi3GetBinary: the unit has no Binary variable");
}
FMI3_EXPORT fmi3Status fmi3SetBinary(fmi3Instance c, const fmi3ValueReference[], std::size_t nvr,
                                     const std::size_t[], const fmi3Binary[], std::size_t) {
  return nvr == 0 && c ? fmi3OK : unsupported(c, "fmi3SetBinary: the unit has no Binary variable");
}
FMI3_EXPORT fmi3Status fmi3GetClock(fmi3Instance c, const fmi3ValueReference[], std::size_t nvr,
                                    fmi3Clock[]) {
  return nvr == 0 && c ? fmi3OK : unsupported(c, "fmi3GetClock: the unit has no clock");
}
FMI3_EXPORT fmi3Status fmi3SetClock(fmi3Instance c, const fmi3ValueReference[], std::size_t nvr,
                                    const fmi3Clock[]) {
  return nvr == 0 && c ? fmi3OK : unsupported(c, "fmi3SetClock: the unit has no clock");
}

FMI3_EXPORT fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance c, fmi3ValueReference, std::size_t*) {
  return unsupported(c, "fmi3GetNumberOfVariableDependencies: the model description lists no dependencies");
}
FMI3_EXPORT fmi3Status fmi3GetVariableDependencies(fmi3Instance c, fmi3ValueReference, std::size_t[],
                                                   fmi3ValueReference[], std::size_t[], fmi3DependencyKind[],
                                                   std::size_t) {
  return unsupported(c, "fmi3GetVariableDependencies: the model description lists no dependencies");
}

// The FMU state: fmu_unit.hpp's functions, the same for both versions.
FMI3_EXPORT fmi3Status fmi3GetFMUState(fmi3Instance c, fmi3FMUState* state) {
  return c ? status(dutycycle::fmu::get_fmu_state(instance(c)->unit, state)) : fmi3Error;
}
FMI3_EXPORT fmi3Status fmi3SetFMUState(fmi3Instance c, fmi3FMUState state) {
  return c ? status(dutycycle::fmu::set_fmu_state(instance(c)->unit, state)) : fmi3Error;
}
FMI3_EXPORT fmi3Status fmi3FreeFMUState(fmi3Instance c, fmi3FMUState* state) {
  return c ? status(dutycycle::fmu::free_fmu_state(instance(c)->unit, state)) : fmi3Error;
}
FMI3_EXPORT fmi3Status fmi3SerializedFMUStateSize(fmi3Instance c, fmi3FMUState state, std::size_t* size) {
  return c ? status(dutycycle::fmu::serialized_fmu_state_size(instance(c)->unit, state, size)) : fmi3Error;
}
FMI3_EXPORT fmi3Status fmi3SerializeFMUState(fmi3Instance c, fmi3FMUState state, fmi3Byte out[],
                                             std::size_t size) {
  return c ? status(dutycycle::fmu::serialize_fmu_state(instance(c)->unit, state, out, size)) : fmi3Error;
}
FMI3_EXPORT fmi3Status fmi3DeserializeFMUState(fmi3Instance c, const fmi3Byte in[], std::size_t size,
                                               fmi3FMUState* state) {
  return c ? status(dutycycle::fmu::deserialize_fmu_state(instance(c)->unit, in, size, state)) : fmi3Error;
}

FMI3_EXPORT fmi3Status fmi3GetDirectionalDerivative(fmi3Instance c, const fmi3ValueReference[], std::size_t,
                                                    const fmi3ValueReference[], std::size_t,
                                                    const fmi3Float64[], std::size_t, fmi3Float64[],
                                                    std::size_t) {
  return unsupported(c, "fmi3GetDirectionalDerivative: not provided (providesDirectionalDerivatives=false)");
}
FMI3_EXPORT fmi3Status fmi3GetAdjointDerivative(fmi3Instance c, const fmi3ValueReference[], std::size_t,
                                                const fmi3ValueReference[], std::size_t, const fmi3Float64[],
                                                std::size_t, fmi3Float64[], std::size_t) {
  return unsupported(c, "fmi3GetAdjointDerivative: not provided (providesAdjointDerivatives=false)");
}
FMI3_EXPORT fmi3Status fmi3EnterConfigurationMode(fmi3Instance c) {
  return unsupported(c, "fmi3EnterConfigurationMode: the unit has no structural parameter");
}
FMI3_EXPORT fmi3Status fmi3ExitConfigurationMode(fmi3Instance c) {
  return unsupported(c, "fmi3ExitConfigurationMode: the unit has no structural parameter");
}

// Clocks: the unit has none.
FMI3_EXPORT fmi3Status fmi3GetIntervalDecimal(fmi3Instance c, const fmi3ValueReference[], std::size_t,
                                              fmi3Float64[], fmi3IntervalQualifier[]) {
  return unsupported(c, "fmi3GetIntervalDecimal: the unit has no clock");
}
FMI3_EXPORT fmi3Status fmi3GetIntervalFraction(fmi3Instance c, const fmi3ValueReference[], std::size_t,
                                               fmi3UInt64[], fmi3UInt64[], fmi3IntervalQualifier[]) {
  return unsupported(c, "fmi3GetIntervalFraction: the unit has no clock");
}
FMI3_EXPORT fmi3Status fmi3GetShiftDecimal(fmi3Instance c, const fmi3ValueReference[], std::size_t,
                                           fmi3Float64[]) {
  return unsupported(c, "fmi3GetShiftDecimal: the unit has no clock");
}
FMI3_EXPORT fmi3Status fmi3GetShiftFraction(fmi3Instance c, const fmi3ValueReference[], std::size_t,
                                            fmi3UInt64[], fmi3UInt64[]) {
  return unsupported(c, "fmi3GetShiftFraction: the unit has no clock");
}
FMI3_EXPORT fmi3Status fmi3SetIntervalDecimal(fmi3Instance c, const fmi3ValueReference[], std::size_t,
                                              const fmi3Float64[]) {
  return unsupported(c, "fmi3SetIntervalDecimal: the unit has no clock");
}
FMI3_EXPORT fmi3Status fmi3SetIntervalFraction(fmi3Instance c, const fmi3ValueReference[], std::size_t,
                                               const fmi3UInt64[], const fmi3UInt64[]) {
  return unsupported(c, "fmi3SetIntervalFraction: the unit has no clock");
}
FMI3_EXPORT fmi3Status fmi3SetShiftDecimal(fmi3Instance c, const fmi3ValueReference[], std::size_t,
                                           const fmi3Float64[]) {
  return unsupported(c, "fmi3SetShiftDecimal: the unit has no clock");
}
FMI3_EXPORT fmi3Status fmi3SetShiftFraction(fmi3Instance c, const fmi3ValueReference[], std::size_t,
                                            const fmi3UInt64[], const fmi3UInt64[]) {
  return unsupported(c, "fmi3SetShiftFraction: the unit has no clock");
}
FMI3_EXPORT fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance c) {
  return unsupported(c, "fmi3EvaluateDiscreteStates: not provided");
}
FMI3_EXPORT fmi3Status fmi3UpdateDiscreteStates(fmi3Instance c, fmi3Boolean*, fmi3Boolean*, fmi3Boolean*,
                                                fmi3Boolean*, fmi3Boolean*, fmi3Float64*) {
  return unsupported(c, "fmi3UpdateDiscreteStates: the unit has no event mode");
}

// Model exchange: not this unit's interface type.
FMI3_EXPORT fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance c) {
  return unsupported(c, "fmi3EnterContinuousTimeMode: a co-simulation unit only");
}
FMI3_EXPORT fmi3Status fmi3CompletedIntegratorStep(fmi3Instance c, fmi3Boolean, fmi3Boolean*, fmi3Boolean*) {
  return unsupported(c, "fmi3CompletedIntegratorStep: a co-simulation unit only");
}
FMI3_EXPORT fmi3Status fmi3SetTime(fmi3Instance c, fmi3Float64) {
  return unsupported(c, "fmi3SetTime: a co-simulation unit only");
}
FMI3_EXPORT fmi3Status fmi3SetContinuousStates(fmi3Instance c, const fmi3Float64[], std::size_t) {
  return unsupported(c, "fmi3SetContinuousStates: a co-simulation unit only");
}
FMI3_EXPORT fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance c, fmi3Float64[], std::size_t) {
  return unsupported(c, "fmi3GetContinuousStateDerivatives: a co-simulation unit only");
}
FMI3_EXPORT fmi3Status fmi3GetEventIndicators(fmi3Instance c, fmi3Float64[], std::size_t) {
  return unsupported(c, "fmi3GetEventIndicators: a co-simulation unit only");
}
FMI3_EXPORT fmi3Status fmi3GetContinuousStates(fmi3Instance c, fmi3Float64[], std::size_t) {
  return unsupported(c, "fmi3GetContinuousStates: a co-simulation unit only");
}
FMI3_EXPORT fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance c, fmi3Float64[], std::size_t) {
  return unsupported(c, "fmi3GetNominalsOfContinuousStates: a co-simulation unit only");
}
FMI3_EXPORT fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance c, std::size_t*) {
  return unsupported(c, "fmi3GetNumberOfEventIndicators: a co-simulation unit only");
}
FMI3_EXPORT fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance c, std::size_t*) {
  return unsupported(c, "fmi3GetNumberOfContinuousStates: a co-simulation unit only");
}

// Co-simulation.
FMI3_EXPORT fmi3Status fmi3EnterStepMode(fmi3Instance c) {
  return unsupported(
      c, "fmi3EnterStepMode: the unit has no event mode; it is in step mode after initialisation");
}
FMI3_EXPORT fmi3Status fmi3GetOutputDerivatives(fmi3Instance c, const fmi3ValueReference[], std::size_t,
                                                const fmi3Int32[], fmi3Float64[], std::size_t) {
  return unsupported(c, "fmi3GetOutputDerivatives: not provided (maxOutputDerivativeOrder=0)");
}
FMI3_EXPORT fmi3Status fmi3DoStep(fmi3Instance c, fmi3Float64 t, fmi3Float64 h, fmi3Boolean,
                                  fmi3Boolean* event_needed, fmi3Boolean* terminate,
                                  fmi3Boolean* early_return, fmi3Float64* last_successful) {
  if (!c) return fmi3Error;
  if (!event_needed || !terminate || !early_return || !last_successful)
    return unsupported(c, "fmi3DoStep: NULL output argument");
  const Status s = instance(c)->unit.do_step(t, h);
  *event_needed = false;
  *terminate = false;
  *early_return = false;
  *last_successful = instance(c)->unit.time_s();
  return status(s);
}
FMI3_EXPORT fmi3Status fmi3ActivateModelPartition(fmi3Instance c, fmi3ValueReference, fmi3Float64) {
  return unsupported(c, "fmi3ActivateModelPartition: a co-simulation unit only");
}
