#include "dutycycle/core/error.hpp"

namespace dutycycle {
void throw_usage(const std::string& message) { throw Error(ExitCode::usage, message); }
void throw_data(const std::string& message) { throw Error(ExitCode::data, message); }
void throw_parameter(const std::string& parameter, const std::string& message) {
  throw ParameterError(parameter, message);
}
}  // namespace dutycycle
