// dutycycle-gen's file manoeuvre: a bench log of t_s,wheel_angle_deg, resampled.
#include "fuzz_support.hpp"

DUTYCYCLE_FUZZ_TARGET(maneuver_log) {
  // 10 Hz keeps the resampled series short for any time span the bounded log can reach.
  fuzz::run_tool_on(
      dutycycle::apps::dutycycle_gen,
      {"--soil", fuzz::data_dir() + "/soils/fertile-loam.json", "--tractor",
       fuzz::data_dir() + "/tractors/t4-75-4rm.json", "--bench",
       fuzz::data_dir() + "/share/bench/paper-platform.json", "--maneuver", "file", "--sample-rate-hz", "10"},
      data, size);
  return 0;
}
