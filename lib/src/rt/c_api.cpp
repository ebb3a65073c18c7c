// The C ABI of dutycycle_rt.h over RtStep: no C++ type or exception crosses it; errors become
// codes and a message kept in the handle (or per thread without one).
#include <cstdio>
#include <exception>
#include <new>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/version.hpp"
#include "dutycycle/rt/rt_options.hpp"
#include "dutycycle/rt/rt_status.hpp"
#include "dutycycle/rt/rt_step.hpp"
#include "dutycycle_rt.h"

struct dc_rt {
  explicit dc_rt(const dutycycle::DutyCycleRequest& request) : step(request) {}
  dutycycle::RtStep step;
  char error[512] = "";  // fixed: setting it in dc_rt_step allocates nothing
};

namespace {

thread_local char thread_error[1024] = "";

void set_message(char* buffer, std::size_t size, const char* message) {
  std::snprintf(buffer, size, "%s", message);
}

void set_error(dc_rt* h, const char* message) {
  if (h)
    set_message(h->error, sizeof h->error, message);
  else
    set_message(thread_error, sizeof thread_error, message);
}

/// The negated exit code of a library error, and its message; the parameter leads when the
/// library names one (it is the options_json key).
int code_of_current_exception(dc_rt* h) {
  try {
    throw;
  } catch (const dutycycle::ParameterError& e) {
    char message[1024];
    std::snprintf(message, sizeof message, "%s: %s", e.parameter().c_str(), e.what());
    set_error(h, message);
    return -static_cast<int>(e.code());
  } catch (const dutycycle::Error& e) {
    set_error(h, e.what());
    return -static_cast<int>(e.code());
  } catch (const std::bad_alloc&) {
    set_error(h, "out of memory");
  } catch (const std::exception& e) {
    set_error(h, e.what());
  } catch (...) {
    set_error(h, "unknown exception");
  }
  return DC_RT_E_INTERNAL;
}

void fail_safe(double* force_N, double* p_A_bar, double* p_B_bar, uint32_t* status, uint32_t bits) {
  if (force_N) *force_N = 0.0;
  if (p_A_bar) *p_A_bar = 0.0;
  if (p_B_bar) *p_B_bar = 0.0;
  if (status) *status = bits;
}

}  // namespace

extern "C" {

int dc_rt_create(const char* soil, const char* tractor, const char* bench, const char* options_json,
                 dc_rt** out) {
  if (!out) {
    set_error(nullptr, "dc_rt_create: out is NULL");
    return DC_RT_E_ARGUMENT;
  }
  *out = nullptr;
  try {
    *out = new dc_rt(dutycycle::rt_request(soil, tractor, bench, options_json));
    return DC_RT_OK;
  } catch (...) {
    return code_of_current_exception(nullptr);
  }
}

int dc_rt_step(dc_rt* h, double t_s, double input, int32_t input_kind, double v_m_per_s, double* force_N,
               double* p_A_bar, double* p_B_bar, uint32_t* status) {
  using namespace dutycycle;
  const uint32_t rejected = rt_status::input_error | rt_status::not_integrated;
  if (!h || !force_N || !p_A_bar || !p_B_bar || !status) {
    fail_safe(force_N, p_A_bar, p_B_bar, status, rejected);
    set_error(h, !h ? "dc_rt_step: the handle is NULL" : "dc_rt_step: an output pointer is NULL");
    return DC_RT_E_ARGUMENT;
  }
  if (input_kind != DC_RT_INPUT_WHEEL_ANGLE_DEG && input_kind != DC_RT_INPUT_ROD_POSITION_M) {
    fail_safe(force_N, p_A_bar, p_B_bar, status, rejected);
    char message[128];
    std::snprintf(message, sizeof message,
                  "dc_rt_step: input_kind %d: expected 0 (wheel angle, deg) or 1 (rod position, m)",
                  static_cast<int>(input_kind));
    set_error(h, message);
    return DC_RT_E_ARGUMENT;
  }
  try {
    const RtOutput o = h->step.step({t_s, input, static_cast<RtInputKind>(input_kind), v_m_per_s});
    if (o.status & rt_status::input_error) {
      // Why, for the caller (a LabVIEW programmer sees only 0x41 otherwise): fixed buffer,
      // snprintf only, so the step still allocates nothing.
      char why[384];
      std::snprintf(h->error, sizeof h->error, "dc_rt_step: %s",
                    format_verdict(h->step.refusal(), why, sizeof why));
    }
    *force_N = o.force_N;
    *p_A_bar = o.p_A_bar;
    *p_B_bar = o.p_B_bar;
    *status = o.status;
    return DC_RT_OK;
  } catch (...) {
    fail_safe(force_N, p_A_bar, p_B_bar, status, rejected);
    return code_of_current_exception(h);
  }
}

int dc_rt_reset(dc_rt* h) {
  if (!h) {
    set_error(nullptr, "dc_rt_reset: the handle is NULL");
    return DC_RT_E_ARGUMENT;
  }
  h->step.reset();
  return DC_RT_OK;
}

void dc_rt_destroy(dc_rt* h) { delete h; }

const char* dc_rt_last_error(const dc_rt* h) { return h ? h->error : thread_error; }

const char* dc_rt_version(void) { return dutycycle::version; }

}  // extern "C"
