// The one libFuzzer executable of all fuzz targets (fuzz_support.hpp). It runs the target its
// name says: tests/fuzz/CMakeLists.txt links fuzz_<target> to it, so `fuzz_table_check CORPUS`
// fuzzes the table checker and `fuzz_table_check crash-...` replays a finding.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"

namespace {
fuzz::Target selected = nullptr;
}

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  std::string name = *argc > 0 ? (*argv)[0] : "";
  name = name.substr(name.find_last_of('/') + 1);
  const std::string prefix = "fuzz_";
  const auto found =
      name.rfind(prefix, 0) == 0 ? fuzz::targets().find(name.substr(prefix.size())) : fuzz::targets().end();
  if (found == fuzz::targets().end()) {
    std::fprintf(stderr, "%s: run as fuzz_<target>, one of:", name.c_str());
    for (const auto& [target, function] : fuzz::targets()) std::fprintf(stderr, " fuzz_%s", target.c_str());
    std::fprintf(stderr, "\n");
    std::exit(2);
  }
  selected = found->second;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return selected(data, size);
}
