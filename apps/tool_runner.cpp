#include "dutycycle_apps/tool_runner.hpp"

#include <cerrno>
#include <cstdio>
#include <exception>
#include <iostream>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/output_file.hpp"
#include "dutycycle_apps/cli_support.hpp"

namespace dutycycle {
namespace {

/// Messages quote input (a CSV header, a bad field): bytes that are not printable ASCII are
/// shown as \xNN, so that one message stays one line of text whatever the input held.
std::string printable(const std::string& message) { return bounded_excerpt(message, message.size()); }

/// The option a tool takes a library parameter from: `sample_rate_hz` is --sample-rate-hz, and
/// the few whose option drops the unit are listed.
std::string option_of(const std::string& parameter) {
  if (parameter == "sinkage_m") return "--sinkage";
  if (parameter == "wheel_load_N") return "--wheel-load";
  if (parameter == "constant_pressure_bar") return "--constant-pressure";
  if (parameter == "inflation_pressure_Pa") return "--inflation-bar";
  std::string option = "--" + parameter;
  for (char& c : option)
    if (c == '_') c = '-';
  return option;
}

/// The tool that reports the stale temporaries an output removes (a plain function pointer).
std::string reporting_tool;

}  // namespace

int run_tool(const std::string& tool_name, const ToolFunction& tool, const std::vector<std::string>& args,
             std::istream& in, std::ostream& out, std::ostream& err) {
  try {
    return tool(args, in, out, err);
  } catch (const ParameterError& e) {
    err << tool_name << ": " << option_of(e.parameter()) << ": " << printable(e.what()) << '\n';
    return static_cast<int>(e.code());
  } catch (const Error& e) {
    err << tool_name << ": " << printable(e.what()) << '\n';
    return static_cast<int>(e.code());
  } catch (const std::exception& e) {
    err << tool_name << ": internal error: " << printable(e.what()) << '\n';
    return static_cast<int>(ExitCode::software);
  }
}

int tool_main(const std::string& tool_name, const ToolFunction& tool, int argc, char** argv) {
  // The tools use C++ streams only: unsynchronised, std::cin and std::cout keep their own
  // buffers (block reads and writes instead of a stdio call per character). The streaming
  // filters flush when their input runs dry (CsvReader::on_wait), not per character through
  // std::cin's tie to std::cout.
  std::ios::sync_with_stdio(false);
  std::vector<std::string> args(argv + 1, argv + argc);
  reporting_tool = tool_name;
  set_stale_temporary_reporter(
      [](const std::string& message) { std::cerr << reporting_tool << ": note: " << message << '\n'; });
  int code = run_tool(tool_name, tool, args, std::cin, std::cout, std::cerr);
  errno = 0;
  std::cout.flush();
  const int error_number = errno;
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (failed && code == 0) {  // a failure the tool already reported is not reported twice
    std::cerr << tool_name << ": " << apps::standard_output_failure(error_number != 0 ? error_number : errno)
              << '\n';
    code = static_cast<int>(ExitCode::io_error);
  }
  return code;
}

}  // namespace dutycycle
