#pragma once
#include <string>
#include <string_view>

namespace dutycycle {
/// Lower-case hex SHA-256 of the bytes (provenance of catalog inputs).
std::string sha256_hex(std::string_view bytes);
}  // namespace dutycycle
