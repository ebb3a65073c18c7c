#pragma once
// The source tree the benchmarks read their catalogs from (set by benchmarks/CMakeLists.txt).
#include <string>

namespace dutycycle::bench {
inline const std::string data_dir = DUTYCYCLE_BENCH_DATA_DIR;
}  // namespace dutycycle::bench
