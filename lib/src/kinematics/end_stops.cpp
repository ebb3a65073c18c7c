#include "dutycycle/kinematics/end_stops.hpp"

#include <cmath>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"

namespace dutycycle {
namespace {
constexpr double rounding_slack = 1e-12;
}

bool EndStops::reach(double u) const {
  return std::isfinite(u) && u >= u_min_m_ * (1 + rounding_slack) && u <= u_max_m_ * (1 + rounding_slack);
}

double EndStops::clamp(double u, bool& beyond) const {
  beyond = false;
  if (u > u_max_m_) {
    beyond = u > u_max_m_ * (1 + rounding_slack);
    return u_max_m_;
  }
  if (u < u_min_m_) {
    beyond = u < u_min_m_ * (1 + rounding_slack);
    return u_min_m_;
  }
  return u;
}

void EndStops::require(double u) const {
  if (reach(u)) return;
  if (rod_)
    throw_data(fmt::format("rod position u = {} m is beyond the end stops (|u| <= {} m)", u, u_max_m_));
  throw_data(fmt::format("actuator travel u = {} m is beyond the end stops ({} <= u <= {} m)", u, u_min_m_,
                         u_max_m_));
}

}  // namespace dutycycle
