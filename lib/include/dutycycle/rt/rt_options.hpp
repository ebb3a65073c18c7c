#pragma once
// The C library's configuration (dutycycle_rt.h: dc_rt_create): catalogs by file or id and the
// model options as one JSON object, mapped onto the request dutycycle-gen --stream builds from
// its command line, so that both compute the same chain.
#include <string>

#include "dutycycle/usecases/duty_cycle_run.hpp"

namespace dutycycle {

/// `soil`, `tractor`, `bench`: catalog files or ids, null or "" for the defaults (fertile-loam,
/// t4-75-4rm, paper-platform). `options_json`: null, "" or a JSON object with the keys
///   "model": "paper" | "extended" | "transient" (model.md §10: the step drives at its speed),
///   "wheel": "rolling" | "locked" (extended and transient),
///   "wheel_load_N", "wheel_load_fraction", "sinkage_m", "omega_eps_deg_per_s": numbers,
///   "sample_rate_hz": the DAQ's nominal scan rate (accepted as dutycycle-gen --stream accepts
///     --sample-rate-hz; the step takes its rates from the samples' times),
///   "contact": a soil-sinkage result file to use instead of solving the contact from `soil`.
/// Throws ParameterError naming the key (unknown keys included) or Error(usage) for text that
/// is not a JSON object.
DutyCycleRequest rt_request(const char* soil, const char* tractor, const char* bench,
                            const char* options_json);

}  // namespace dutycycle
