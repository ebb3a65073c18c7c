#pragma once
// A scratch directory per test process under the temporary directory: the test runs of several
// builds (CI's release and sanitizer builds, developers' worktrees) share /tmp, and a fixed name
// let one run delete another's files.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace dutycycle::test {

/// temp_directory_path()/<stem>-<pid>, created if missing (its old contents removed when
/// `fresh`).
inline std::filesystem::path scratch_dir(const std::string& stem, bool fresh = true) {
  const auto dir = std::filesystem::temp_directory_path() / (stem + "-" + std::to_string(::getpid()));
  if (fresh) std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace dutycycle::test
