#include "dutycycle/io/catalog_path.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"

namespace dutycycle {

namespace {

/// The installed data next to a binary: <prefix>/share/dutycycle for <prefix>/bin/tool,
/// <prefix>/lib/libdutycycle_rt.so or <prefix>/lib/<multiarch>/libdutycycle_rt.so.
std::string installed_data_beside(const std::filesystem::path& binary) {
  std::error_code ec;
  std::filesystem::path prefix = binary.parent_path().parent_path();
  for (int up = 0; up < 2 && !prefix.empty(); ++up, prefix = prefix.parent_path()) {
    const std::filesystem::path installed = prefix / "share" / "dutycycle";
    if (std::filesystem::is_directory(installed / "soils", ec)) return installed.string();
  }
  return {};
}

}  // namespace

std::string data_directory() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("DUTYCYCLE_DATA_DIR"); env && *env) return env;
  // Installed: the binary holding this code (a tool, or the C library loaded by another
  // program) finds <prefix>/share/dutycycle.
  std::error_code ec;
  static const char here = 0;  // an object of this binary, for dladdr
  Dl_info module{};
  if (dladdr(&here, &module) != 0 && module.dli_fname && module.dli_fname[0] == '/') {
    const std::string installed = installed_data_beside(fs::canonical(module.dli_fname, ec));
    if (!ec && !installed.empty()) return installed;
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::string installed = installed_data_beside(exe);
    if (!installed.empty()) return installed;
  }
  return DUTYCYCLE_SOURCE_DATA_DIR;
}

std::string resolve_catalog(const std::string& argument, const std::string& kind) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(argument, ec) || argument.find('/') != std::string::npos || argument.ends_with(".json"))
    return argument;  // a path: reading it reports what is wrong with it
  return resolve_catalog_id(argument, kind, data_directory());
}

std::string resolve_catalog_id(const std::string& argument, const std::string& kind,
                               const std::string& data_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // The bench lives in share/bench in the source tree and in bench/ when installed.
  fs::path directory = fs::path(data_dir) / (kind == "bench" ? "share/bench" : kind);
  if (kind == "bench" && !fs::is_directory(directory, ec)) directory = fs::path(data_dir) / "bench";
  const fs::path candidate = directory / (argument + ".json");
  if (fs::is_regular_file(candidate, ec)) return candidate.string();
  std::vector<std::string> ids;
  for (const auto& entry : fs::directory_iterator(directory, ec))
    if (entry.path().extension() == ".json") ids.push_back(entry.path().stem().string());
  std::sort(ids.begin(), ids.end());
  throw Error(
      ExitCode::no_input,
      fmt::format("{}: no such file, and no catalog id \"{}\" in {} (available: {})", argument, argument,
                  directory.string(), ids.empty() ? "none" : fmt::format("{}", fmt::join(ids, ", "))));
}

}  // namespace dutycycle
