// soil-sinkage's filter mode: its CSV reader, parameter columns and the solver on every row.
#include "fuzz_support.hpp"

DUTYCYCLE_FUZZ_TARGET(soil_sinkage_filter) {
  if (size > 4096) return 0;  // each row is a full solve: keep an iteration short
  fuzz::run_tool_on(dutycycle::apps::soil_sinkage,
                    {"--soil", fuzz::data_dir() + "/soils/moist-heavy-clay.json", "--tractor",
                     fuzz::data_dir() + "/tractors/t6-180.json", "--from", "-"},
                    data, size);
  return 0;
}
