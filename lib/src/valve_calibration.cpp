#include "dutycycle/valve_calibration.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "dutycycle/error.hpp"

namespace dutycycle {

double CalibrationBranch::command_for(double p, bool& below) const {
  below = false;
  if (p <= pressure_Pa.front()) {
    below = p < pressure_Pa.front();
    return command.front();
  }
  if (p > pressure_Pa.back())
    throw_data(fmt::format("set-point {:.3f} bar is above the calibrated range (highest {:.3f} bar): "
                           "calibrate the valve higher or lower the set-point",
                           p / 1e5, pressure_Pa.back() / 1e5));
  const auto upper = std::lower_bound(pressure_Pa.begin(), pressure_Pa.end(), p);
  const std::size_t i = static_cast<std::size_t>(upper - pressure_Pa.begin());
  const double w = (p - pressure_Pa[i - 1]) / (pressure_Pa[i] - pressure_Pa[i - 1]);
  return command[i - 1] + w * (command[i] - command[i - 1]);
}

namespace {
CalibrationBranch branch_from_json(const nlohmann::json& points, const std::string& where) {
  CalibrationBranch b;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double c = points[i].at("command").get<double>(), p = points[i].at("pressure_Pa").get<double>();
    if (i > 0 && !(c > b.command.back() && p > b.pressure_Pa.back()))
      throw_data(fmt::format("{}/{}: command {} and pressure {} Pa do not both increase over the "
                             "previous point (a branch must be invertible)",
                             where, i, c, p));
    b.command.push_back(c);
    b.pressure_Pa.push_back(p);
  }
  return b;
}
}  // namespace

ValveCalibration valve_calibration_from_document(const JsonDocument& d) {
  validate_json(d.value, "valve-calibration.schema.json", d.source);
  ValveCalibration c;
  c.id = d.value.at("id").get<std::string>();
  c.command_unit = d.value.at("command_unit").get<std::string>();
  const auto where = [&](const char* valve, const char* branch) {
    return fmt::format("{}: /{}/{}", d.source, valve, branch);
  };
  c.A_rising = branch_from_json(d.value["A"]["rising"], where("A", "rising"));
  c.A_falling = branch_from_json(d.value["A"]["falling"], where("A", "falling"));
  c.B_rising = branch_from_json(d.value["B"]["rising"], where("B", "rising"));
  c.B_falling = branch_from_json(d.value["B"]["falling"], where("B", "falling"));
  return c;
}

}  // namespace dutycycle
