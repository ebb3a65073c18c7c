#pragma once
// One place maps failures to exit codes (BSD sysexits, as the README lists them).
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace dutycycle {

enum class ExitCode : int {
  ok = 0,
  usage = 64,        // EX_USAGE: bad option or option value
  data = 65,         // EX_DATAERR: input that is malformed or physically impossible
  no_input = 66,     // EX_NOINPUT: a file that cannot be opened or read
  unavailable = 69,  // EX_UNAVAILABLE: a service cannot start (a socket that cannot be bound)
  software = 70,     // EX_SOFTWARE: an internal error (a bug)
  cant_create = 73,  // EX_CANTCREAT: an output file that cannot be created
  io_error = 74,     // EX_IOERR: a failed write
  limited = 79,      // --strict: a table with passive- or pressure-limited points (not in sysexits)
};

/// An error a tool reports as one line on stderr and turns into its exit code.
class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const noexcept { return code_; }

 private:
  ExitCode code_;
};

/// A request the library refuses (exit 64): it names the parameter as the library knows it
/// (`sample_rate_hz`, the name the provenance uses), the value and what was expected, never a
/// command-line flag. A tool that took the parameter from an option names that option in front
/// of the message (apps/tool_runner).
class ParameterError : public Error {
 public:
  ParameterError(std::string parameter, const std::string& message)
      : Error(ExitCode::usage, message), parameter_(std::move(parameter)) {}
  const std::string& parameter() const noexcept { return parameter_; }

 private:
  std::string parameter_;
};

/// "where: " in front of a message, or nothing when `where` is empty (the context a caller names,
/// e.g. the input line a filter row came from).
inline std::string message_prefix(const std::string& where) { return where.empty() ? "" : where + ": "; }

/// Input quoted in a message, bounded: at most `max_bytes` of it (then "..."), every byte that is
/// not printable ASCII (a NUL included) shown as \xNN. A message never carries an unbounded
/// value, and a NUL never cuts one short (a C caller reads it as a C string).
std::string bounded_excerpt(std::string_view text, std::size_t max_bytes = 60);

[[noreturn]] void throw_usage(const std::string& message);
[[noreturn]] void throw_data(const std::string& message);
[[noreturn]] void throw_parameter(const std::string& parameter, const std::string& message);

}  // namespace dutycycle
