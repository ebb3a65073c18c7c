#include "dutycycle/model/valve_calibration.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/interpolation.hpp"
#include "dutycycle/core/units.hpp"

namespace dutycycle {

double CalibrationBranch::command_for(double p, bool& below) const {
  below = false;
  if (p <= pressure_Pa.front()) {
    below = p < pressure_Pa.front();
    return command.front();
  }
  if (p > pressure_Pa.back())
    throw_data(
        fmt::format("set-point {:.3f} bar is above the calibrated range (highest {:.3f} bar): "
                    "calibrate the valve higher or lower the set-point",
                    units::Pa_to_bar(p), units::Pa_to_bar(pressure_Pa.back())));
  const auto upper = std::lower_bound(pressure_Pa.begin(), pressure_Pa.end(), p);
  const std::size_t i = static_cast<std::size_t>(upper - pressure_Pa.begin());
  return interpolate_linear(pressure_Pa[i - 1], command[i - 1], pressure_Pa[i], command[i], p);
}

}  // namespace dutycycle
