#include "dutycycle/core/error.hpp"

namespace dutycycle {
std::string bounded_excerpt(std::string_view text, std::size_t max_bytes) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < max_bytes; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 0x0f];
    }
  }
  if (text.size() > max_bytes) out += "...";
  return out;
}

void throw_usage(const std::string& message) { throw Error(ExitCode::usage, message); }
void throw_data(const std::string& message) { throw Error(ExitCode::data, message); }
void throw_parameter(const std::string& parameter, const std::string& message) {
  throw ParameterError(parameter, message);
}
}  // namespace dutycycle
