// axle-kin's filter mode: bare values or a CSV with the column, through the closed form.
#include "fuzz_support.hpp"

DUTYCYCLE_FUZZ_TARGET(axle_kin_filter) {
  const std::string column = size > 0 && data[0] % 3 == 0   ? "wheel_angle_deg"
                             : size > 0 && data[0] % 3 == 1 ? "gamma_R_deg"
                                                            : "u_m";
  fuzz::run_tool_on(dutycycle::apps::axle_kin,
                    {"--tractor", fuzz::data_dir() + "/tractors/t4-75-4rm.json", "--bench",
                     fuzz::data_dir() + "/share/bench/paper-platform.json", "--from", column},
                    data, size);
  return 0;
}
