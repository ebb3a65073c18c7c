// dc_rt_create's options JSON (rt_request, the parser behind it, with the FMU parameters passed
// through it): any text either builds a request or is refused with exit code 64 and a message of
// ours, bounded, one line of printable text (never the JSON library's text, never a crash or a
// stack overflow on deep nesting). The soil is given, so that no option makes it read a file.
#include <cstdlib>
#include <string>

#include "dutycycle/core/error.hpp"
#include "dutycycle/rt/rt_options.hpp"
#include "fuzz_support.hpp"

DUTYCYCLE_FUZZ_TARGET(rt_options) {
  using namespace dutycycle;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string soil = std::string(DUTYCYCLE_FUZZ_DATA_DIR) + "/soils/fertile-loam.json";
  try {
    (void)rt_request(soil.c_str(), nullptr, nullptr,
                     text.c_str());  // (the C string ends at a NUL, as for a C caller)
  } catch (const Error& e) {
    if (e.code() != ExitCode::usage) std::abort();  // options are usage errors only
    const std::string message = e.what();
    // Our messages quote bounded excerpts: a few hundred bytes, whatever the input's size.
    // (An excerpt of the input may itself hold the library's marker: only an unquoted one leaks.)
    const bool leaked = message.find("json.exception") != std::string::npos &&
                        text.find("json.exception") == std::string::npos;
    if (message.size() > 600 || leaked) std::abort();
    for (const char c : message)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) std::abort();
    if (const auto* p = dynamic_cast<const ParameterError*>(&e)) {
      for (const char c : p->parameter())
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) std::abort();
    }
  }
  return 0;
}
