#include "dutycycle/io/catalog_path.hpp"

#include <link.h>

#include <algorithm>
#include <cstdint>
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

/// The path of the loaded object (executable or shared library) that holds `address`, as the
/// dynamic loader opened it: "" for the main program. dl_iterate_phdr rather than dladdr: it has
/// been in libc itself since glibc 2.2.4, where dladdr moved there from libdl only in 2.34 (the
/// portable C library must load on an older glibc, share/doc/cosim.md).
std::string object_holding(const void* address) {
  struct Search {
    std::uintptr_t address;
    std::string path;
  } search{reinterpret_cast<std::uintptr_t>(address), {}};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        auto* s = static_cast<Search*>(data);
        for (int i = 0; i < info->dlpi_phnum; ++i) {
          const auto& ph = info->dlpi_phdr[i];
          const std::uintptr_t begin = info->dlpi_addr + ph.p_vaddr;
          if (ph.p_type == PT_LOAD && s->address >= begin && s->address < begin + ph.p_memsz) {
            s->path = info->dlpi_name ? info->dlpi_name : "";
            return 1;
          }
        }
        return 0;
      },
      &search);
  return search.path;
}

}  // namespace

std::string data_directory() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("DUTYCYCLE_DATA_DIR"); env && *env) return env;
  // Installed: the binary holding this code (a tool, or the C library loaded by another
  // program) finds <prefix>/share/dutycycle.
  std::error_code ec;
  static const char here = 0;  // an object of this binary
  if (const std::string module = object_holding(&here); module.starts_with('/')) {
    const std::string installed = installed_data_beside(fs::canonical(module, ec));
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
