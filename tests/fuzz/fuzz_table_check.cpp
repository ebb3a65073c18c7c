// lut-export --check: a table file (first byte picks tsv, csv, json or tdms) and, for text
// tables, a sidecar (the bytes after the first NUL), written to a scratch directory.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "dutycycle/core/error.hpp"
#include "dutycycle/tables/table_formats.hpp"
#include "fuzz_support.hpp"

DUTYCYCLE_FUZZ_TARGET(table_check) {
  if (size == 0) return 0;
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("dutycycle-fuzz-check-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  static const char* extensions[] = {".tsv", ".csv", ".json", ".tdms"};
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  const auto split = bytes.find('\0');
  const std::string path = (dir / (std::string("t") + extensions[data[0] % 4])).string();
  std::ofstream(path, std::ios::binary) << bytes.substr(0, split);
  std::ofstream(dutycycle::sidecar_path(path), std::ios::binary)
      << (split == std::string::npos ? std::string() : bytes.substr(split + 1));
  try {
    dutycycle::check_table_file(path);
  } catch (const dutycycle::Error&) {
  }
  return 0;
}
