// The unit's FMI 2.0 co-simulation interface (FMI 2.0.4, chapters 2 and 4): the functions and
// types as the standard's text defines them, declared here (the standard's headers are not a
// Debian package), over fmu::Unit. Every function the standard requires of a co-simulation
// unit exists; those it does not support (input and output derivatives, asynchronous steps)
// return fmi2Error with a message.
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <string>

#include "dutycycle/rt/fmu_unit.hpp"

#define FMI2_EXPORT extern "C" __attribute__((visibility("default")))

using fmi2Component = void*;
using fmi2ComponentEnvironment = void*;
using fmi2FMUstate = void*;
using fmi2ValueReference = unsigned int;
using fmi2Real = double;
using fmi2Integer = int;
using fmi2Boolean = int;
using fmi2Char = char;
using fmi2String = const fmi2Char*;
using fmi2Byte = char;

enum fmi2Status { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending };
enum fmi2Type { fmi2ModelExchange, fmi2CoSimulation };
enum fmi2StatusKind { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated };

struct fmi2CallbackFunctions {
  void (*logger)(fmi2ComponentEnvironment, fmi2String instanceName, fmi2Status, fmi2String category,
                 fmi2String message, ...);
  void* (*allocateMemory)(std::size_t, std::size_t);
  void (*freeMemory)(void*);
  void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
  fmi2ComponentEnvironment componentEnvironment;
};

#ifndef DUTYCYCLE_FMU_TOKEN
#error "DUTYCYCLE_FMU_TOKEN: the unit's GUID, the same as in its modelDescription.xml"
#endif

namespace {

using dutycycle::fmu::Status;

struct Instance final : dutycycle::fmu::Log {
  Instance(const char* name, const fmi2CallbackFunctions& cb, std::string resources)
      : name(name), callbacks(cb), unit(std::move(resources), *this) {}
  void message(Status status, const char* category, const char* text) override {
    // "%s": the text is the unit's, never a format (the logger formats its message argument).
    if (callbacks.logger)
      callbacks.logger(callbacks.componentEnvironment, name.c_str(), static_cast<fmi2Status>(status),
                       category, "%s", text);
  }
  std::string name;
  fmi2CallbackFunctions callbacks;
  double start_time_s = 0.0;  ///< fmi2SetupExperiment's
  dutycycle::fmu::Unit unit;
};

fmi2Status status(Status s) { return static_cast<fmi2Status>(s); }

Instance* instance(fmi2Component c) { return static_cast<Instance*>(c); }

/// fmi2Get*/fmi2Set* over arrays (fmi2ValueReference is the unit's 32-bit value reference).
template <class F>
fmi2Status each(fmi2Component c, const fmi2ValueReference vr[], std::size_t nvr, F&& f) {
  static_assert(sizeof(fmi2ValueReference) == sizeof(std::uint32_t));
  return c ? status(dutycycle::fmu::each_reference(instance(c)->unit, vr, nvr, f)) : fmi2Error;
}

fmi2Status unsupported(fmi2Component c, const char* what) {
  if (!c) return fmi2Error;
  return status(instance(c)->unit.fail(what));
}

}  // namespace

FMI2_EXPORT const char* dutycycle_fmu_instantiation_token(void) { return DUTYCYCLE_FMU_TOKEN; }

FMI2_EXPORT const char* fmi2GetTypesPlatform(void) { return "default"; }
FMI2_EXPORT const char* fmi2GetVersion(void) { return "2.0"; }

FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean, std::size_t, const fmi2String[]) {
  // Errors are always logged (the one category); nothing else is.
  return c ? fmi2OK : fmi2Error;
}

FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid,
                                          fmi2String resources, const fmi2CallbackFunctions* functions,
                                          fmi2Boolean, fmi2Boolean) {
  if (!functions || !functions->logger) return nullptr;
  const auto refuse = [&](const char* message) -> fmi2Component {
    functions->logger(functions->componentEnvironment, name ? name : "", fmi2Error, "logStatusError", "%s",
                      message);
    return nullptr;
  };
  if (!name || !*name) return refuse("fmi2Instantiate: the instance name is empty");
  if (type != fmi2CoSimulation) return refuse("fmi2Instantiate: this unit is for co-simulation only");
  if (!guid || std::strcmp(guid, DUTYCYCLE_FMU_TOKEN) != 0)
    return refuse("fmi2Instantiate: the GUID is not this unit's (" DUTYCYCLE_FMU_TOKEN ")");
  const std::string folder = dutycycle::fmu::path_of_file_uri(resources);
  if (folder.empty()) return refuse("fmi2Instantiate: fmuResourceLocation is not a local file URI");
  try {
    return new Instance(name, *functions, folder);
  } catch (const std::bad_alloc&) {
    return refuse("fmi2Instantiate: out of memory");
  }
}

FMI2_EXPORT void fmi2FreeInstance(fmi2Component c) { delete instance(c); }

FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real, fmi2Real start,
                                           fmi2Boolean, fmi2Real) {
  if (!c) return fmi2Error;
  instance(c)->start_time_s = start;
  return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return c ? status(instance(c)->unit.enter_initialization(instance(c)->start_time_s)) : fmi2Error;
}
FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return c ? status(instance(c)->unit.exit_initialization()) : fmi2Error;
}
FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
  return c ? status(instance(c)->unit.terminate()) : fmi2Error;
}
FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c) {
  if (!c) return fmi2Error;
  instance(c)->start_time_s = 0.0;
  return status(instance(c)->unit.reset());
}

FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], std::size_t nvr,
                                   fmi2Real value[]) {
  return each(c, vr, nvr,
              [&](auto& u, fmi2ValueReference r, std::size_t i) { return u.get_real(r, value[i]); });
}
FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], std::size_t nvr,
                                      fmi2Integer value[]) {
  return each(c, vr, nvr, [&](auto& u, fmi2ValueReference r, std::size_t i) {
    std::int32_t v = 0;
    const Status s = u.get_integer(r, v);
    value[i] = v;
    return s;
  });
}
FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference[], std::size_t nvr,
                                      fmi2Boolean[]) {
  return nvr == 0 && c ? fmi2OK : unsupported(c, "fmi2GetBoolean: the unit has no Boolean variable");
}
FMI2_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], std::size_t nvr,
                                     fmi2String value[]) {
  return each(c, vr, nvr,
              [&](auto& u, fmi2ValueReference r, std::size_t i) { return u.get_string(r, value[i]); });
}
FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], std::size_t nvr,
                                   const fmi2Real value[]) {
  return each(c, vr, nvr,
              [&](auto& u, fmi2ValueReference r, std::size_t i) { return u.set_real(r, value[i]); });
}
FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], std::size_t nvr,
                                      const fmi2Integer value[]) {
  return each(c, vr, nvr,
              [&](auto& u, fmi2ValueReference r, std::size_t i) { return u.set_integer(r, value[i]); });
}
FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference[], std::size_t nvr,
                                      const fmi2Boolean[]) {
  return nvr == 0 && c ? fmi2OK : unsupported(c, "fmi2SetBoolean: the unit has no Boolean variable");
}
FMI2_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], std::size_t nvr,
                                     const fmi2String value[]) {
  return each(c, vr, nvr,
              [&](auto& u, fmi2ValueReference r, std::size_t i) { return u.set_string(r, value[i]); });
}

// The FMU state: fmu_unit.hpp's functions, the same for both versions.
FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return c ? status(dutycycle::fmu::get_fmu_state(instance(c)->unit, state)) : fmi2Error;
}
FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
  return c ? status(dutycycle::fmu::set_fmu_state(instance(c)->unit, state)) : fmi2Error;
}
FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return c ? status(dutycycle::fmu::free_fmu_state(instance(c)->unit, state)) : fmi2Error;
}
FMI2_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, std::size_t* size) {
  return c ? status(dutycycle::fmu::serialized_fmu_state_size(instance(c)->unit, state, size)) : fmi2Error;
}
FMI2_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte out[],
                                             std::size_t size) {
  return c ? status(dutycycle::fmu::serialize_fmu_state(instance(c)->unit, state,
                                                        reinterpret_cast<unsigned char*>(out), size))
           : fmi2Error;
}
FMI2_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte in[], std::size_t size,
                                               fmi2FMUstate* state) {
  return c ? status(dutycycle::fmu::deserialize_fmu_state(
                 instance(c)->unit, reinterpret_cast<const unsigned char*>(in), size, state))
           : fmi2Error;
}

FMI2_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], std::size_t,
                                                    const fmi2ValueReference[], std::size_t, const fmi2Real[],
                                                    fmi2Real[]) {
  return unsupported(c, "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative=false)");
}
FMI2_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], std::size_t,
                                                   const fmi2Integer[], const fmi2Real[]) {
  return unsupported(c,
                     "fmi2SetRealInputDerivatives: inputs are not interpolated (canInterpolateInputs=false)");
}
FMI2_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], std::size_t,
                                                    const fmi2Integer[], fmi2Real[]) {
  return unsupported(c, "fmi2GetRealOutputDerivatives: not provided (maxOutputDerivativeOrder=0)");
}

FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean) {
  return c ? status(instance(c)->unit.do_step(t, h)) : fmi2Error;
}
FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component c) {
  return unsupported(c, "fmi2CancelStep: steps are synchronous (canRunAsynchronuously=false)");
}
FMI2_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
  return unsupported(c, "fmi2GetStatus: steps are synchronous; nothing is pending");
}
FMI2_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Real* value) {
  if (!c || !value) return fmi2Error;
  if (kind != fmi2LastSuccessfulTime) return unsupported(c, "fmi2GetRealStatus: only fmi2LastSuccessfulTime");
  *value = instance(c)->unit.time_s();
  return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return unsupported(c, "fmi2GetIntegerStatus: no integer status");
}
FMI2_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Boolean* value) {
  if (!c || !value) return fmi2Error;
  if (kind != fmi2Terminated) return unsupported(c, "fmi2GetBooleanStatus: only fmi2Terminated");
  *value = 0;  // the unit never asks to end the simulation
  return fmi2OK;
}
FMI2_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return unsupported(c, "fmi2GetStringStatus: nothing is pending");
}
