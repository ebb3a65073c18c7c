// dutycycle-gen --stream: the co-simulation reader, one row per line.
#include "fuzz_support.hpp"

DUTYCYCLE_FUZZ_TARGET(stream_samples) {
  fuzz::run_tool_on(dutycycle::apps::dutycycle_gen,
                    {"--soil", fuzz::data_dir() + "/soils/asphalt.json", "--tractor",
                     fuzz::data_dir() + "/tractors/t4-75-4rm.json", "--bench",
                     fuzz::data_dir() + "/share/bench/paper-platform.json", "--stream"},
                    data, size);
  return 0;
}
