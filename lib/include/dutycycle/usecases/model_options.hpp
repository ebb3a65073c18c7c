#pragma once
// The options of the duty-cycle model a co-simulation runs, defined once: the C library's
// options JSON (dc_rt_create, and the FMU parameters passed through it) and the tools'
// command-line options (dutycycle-rt; soil-sinkage and dutycycle-gen where they take the same
// option) read the same names, ranges and defaults from this table, and refuse the same values.
// share/doc/cosim.md and dutycycle_rt.h print it (tests/rt/test_model_options.cpp compares).
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "dutycycle/terramechanics/transient/contact_conventions.hpp"
#include "dutycycle/terramechanics/transient/transient_contact.hpp"
#include "dutycycle/usecases/duty_cycle_run.hpp"

namespace dutycycle {

enum class OptionType { number, text };

/// Where an option came from: the message names it as that door does.
enum class OptionDoor {
  command_line,  ///< "--wheel-load -1: expected a positive load in N" (Error usage)
  options_json,  ///< ParameterError("wheel_load_N", "-1: expected a positive load in N")
};

struct ModelOption {
  std::string_view key;   ///< the options JSON key
  std::string_view flag;  ///< the tools' option
  OptionType type;
  std::string_view range;          ///< the accepted values, as documented
  std::string_view default_value;  ///< what applies without it
  std::string_view meaning;
  std::string_view expected;  ///< the refusal's "expected ..."
};

/// Every option, in the documented order.
std::span<const ModelOption> model_options();
/// The option of `key`, or null.
const ModelOption* find_model_option(std::string_view key);

/// The options as given at either door (absent: the default).
struct ModelOptionValues {
  std::optional<std::string> model, wheel, tyre, transient_grid, conventions, contact;
  std::optional<double> wheel_load_N, wheel_load_fraction, sinkage_m, inflation_bar, omega_eps_deg_per_s,
      sample_rate_hz;
  /// The value of `key`'s slot (`key` from the table; null for none).
  std::optional<std::string>* text(std::string_view key);
  std::optional<double>* number(std::string_view key);
};

/// Refuses `shown` for `option` as `door` names it: Error(usage) or ParameterError(key).
[[noreturn]] void refuse_option(const ModelOption& option, std::string_view shown, OptionDoor door);
/// Checks a number against its option's range (refuse_option otherwise).
void check_option_number(std::string_view key, double value, OptionDoor door);

/// "NXxNY": NX even in [2, 4096], NY in [1, 4096]; false otherwise.
bool parse_transient_grid(std::string_view text, TransientGrid& grid);
/// The grid of `text`, or refuse_option naming transient_grid.
TransientGrid transient_grid_of(std::string_view text, OptionDoor door);

/// The conventions `text` names ("paper" or "scm", model.md §14), or refuse_option naming
/// conventions.
ContactConventions conventions_of(std::string_view text, OptionDoor door);

/// The co-simulation's request (the stream: rates by backward difference) from the options and
/// the catalogs (file or id; empty: the defaults fertile-loam, t4-75-4rm, paper-platform).
/// Checks every range and combination; reads the contact file when one is given.
DutyCycleRequest stream_request(const ModelOptionValues& values, const std::string& soil,
                                const std::string& tractor, const std::string& bench, OptionDoor door);

}  // namespace dutycycle
