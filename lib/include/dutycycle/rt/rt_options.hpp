#pragma once
// The C library's configuration (dutycycle_rt.h: dc_rt_create): catalogs by file or id and the
// model options as one JSON object, mapped onto the request dutycycle-gen --stream builds from
// its command line, so that both compute the same chain.
#include <string>

#include "dutycycle/usecases/duty_cycle_run.hpp"

namespace dutycycle {

/// `soil`, `tractor`, `bench`: catalog files or ids, null or "" for the defaults (fertile-loam,
/// t4-75-4rm, paper-platform). `options_json`: null, "" or a JSON object whose keys are the
/// options of the table (usecases/model_options.hpp), with its ranges: the same options the
/// tools take on their command line. The text is checked before it is parsed: nesting at most
/// json_max_depth, every number within a double's range. Throws ParameterError naming the key
/// (unknown keys included) or Error(usage) for text that is not one JSON object; a message
/// never quotes more than a bounded excerpt of the input, with its control bytes escaped.
DutyCycleRequest rt_request(const char* soil, const char* tractor, const char* bench,
                            const char* options_json);

}  // namespace dutycycle
