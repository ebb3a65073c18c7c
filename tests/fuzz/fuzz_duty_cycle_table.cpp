// lut-export's duty-cycle reader and table builder (tsv to memory).
#include "fuzz_support.hpp"

DUTYCYCLE_FUZZ_TARGET(duty_cycle_table) {
  fuzz::run_tool_on(dutycycle::apps::lut_export,
                    {"--bench", fuzz::data_dir() + "/share/bench/paper-platform.json", "--points", "7"}, data,
                    size);
  return 0;
}
