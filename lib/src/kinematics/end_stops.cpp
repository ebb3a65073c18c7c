#include "dutycycle/kinematics/end_stops.hpp"

#include <cmath>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"

namespace dutycycle {
namespace {
constexpr double rounding_slack = 1e-12;
}

bool EndStops::reach(double u) const {
  return std::isfinite(u) && std::abs(u) <= half_stroke_m_ * (1 + rounding_slack);
}

double EndStops::clamp(double u, bool& beyond) const {
  beyond = false;
  if (!(std::abs(u) > half_stroke_m_)) return u;
  beyond = std::abs(u) > half_stroke_m_ * (1 + rounding_slack);
  return std::copysign(half_stroke_m_, u);
}

void EndStops::require(double u) const {
  if (!reach(u))
    throw_data(fmt::format("rod position u = {} m is beyond the end stops (|u| <= {} m)", u, half_stroke_m_));
}

}  // namespace dutycycle
