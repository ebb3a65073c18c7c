#pragma once
// What every fuzz target shares: run a tool in-process on the fuzz input as stdin, and accept
// only the outcomes a tool may have (any exit code it documents), never a crash or a hang; and
// the registry that puts all targets in one libFuzzer executable (fuzz_main.cpp), each reached
// through a link named fuzz_<target> (one build and one link instead of one per target).
#include <cstdint>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dutycycle_apps/tool_runner.hpp"
#include "dutycycle_apps/tools.hpp"

namespace fuzz {

/// A fuzz target: libFuzzer's LLVMFuzzerTestOneInput for one reader.
using Target = int (*)(const std::uint8_t* data, std::size_t size);

/// Every target by name (fuzz_<name> runs it).
inline std::map<std::string, Target>& targets() {
  static std::map<std::string, Target> registry;
  return registry;
}

struct Registration {
  Registration(const char* name, Target target) { targets()[name] = target; }
};

inline std::string data_dir() { return DUTYCYCLE_FUZZ_DATA_DIR; }

/// Runs a tool on `input` as stdin; aborts (a finding) on an exit code no tool documents.
inline void run_tool_on(const dutycycle::ToolFunction& tool, const std::vector<std::string>& args,
                        const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::ostringstream out, err;
  const int code = dutycycle::run_tool("fuzz", tool, args, in, out, err);
  // 70 (internal error) or any undocumented code is a finding; so is an error without a message.
  if (code != 0 && code != 64 && code != 65 && code != 66) std::abort();
  if (code != 0 && (err.str().empty() || err.str().back() != '\n')) std::abort();
}

}  // namespace fuzz

/// Defines the target `name` (its body takes `data` and `size`, returns 0) and registers it.
#define DUTYCYCLE_FUZZ_TARGET(name)                                                    \
  static int fuzz_target_##name(const std::uint8_t* data, std::size_t size);           \
  static const fuzz::Registration fuzz_registration_##name(#name, fuzz_target_##name); \
  static int fuzz_target_##name(const std::uint8_t* data, std::size_t size)
