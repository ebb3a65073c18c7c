#include "dutycycle/chain/sample_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dutycycle/chain/maneuver_log.hpp"
#include "dutycycle/core/units.hpp"

namespace dutycycle {
namespace {

bool within(double value, double min, double max) {
  return std::isfinite(value) && value >= min && value <= max;
}

SampleVerdict refuse(const char* field, double value, double min, double max, const char* unit,
                     const char* note) {
  return {field, value, min, max, unit, note};
}

}  // namespace

SampleLimits::SampleLimits(const DutyCycleChain& c) : chain(&c) {
  const SteeringAxle& axle = c.axle();
  const double a = units::rad_to_deg(c.steering_unit().wheel_angle_rad(axle.u_min()));
  const double b = units::rad_to_deg(c.steering_unit().wheel_angle_rad(axle.u_max()));
  const double travel = std::abs(b - a);
  wheel_min_deg = std::min(a, b) - wheel_margin_travels * travel;
  wheel_max_deg = std::max(a, b) + wheel_margin_travels * travel;
  u_min_m = axle.u_min();
  u_max_m = axle.u_max();
}

SampleVerdict check_sample(const SampleLimits& limits, double t_s, double value, SampleInput input,
                           double v_m_per_s) {
  if (!within(t_s, -SampleLimits::time_s, SampleLimits::time_s))
    return refuse("t_s", t_s, -SampleLimits::time_s, SampleLimits::time_s, "s", "a time in s");
  if (!within(v_m_per_s, -max_vehicle_speed_m_per_s, max_vehicle_speed_m_per_s))
    return refuse("v_m_per_s", v_m_per_s, -max_vehicle_speed_m_per_s, max_vehicle_speed_m_per_s, "m/s",
                  "a tractor's speed, signed");
  if (input == SampleInput::rod_position_m) {
    // reach(): the stops, up to a rounding hair beyond them (which is the stop)
    if (!std::isfinite(value) || !limits.chain->axle().end_stops().reach(value))
      return refuse("u_m", value, limits.u_min_m, limits.u_max_m, "m",
                    "the rod's travel between the end stops");
  } else if (!within(value, limits.wheel_min_deg, limits.wheel_max_deg)) {
    return refuse("wheel_angle_deg", value, limits.wheel_min_deg, limits.wheel_max_deg, "deg",
                  "the steering unit's travel to the end stops, plus one lock-to-lock travel beyond each");
  }
  return {};
}

const char* format_verdict(const SampleVerdict& v, char* buffer, std::size_t size) {
  if (v.ok()) {
    std::snprintf(buffer, size, "accepted");
    return buffer;
  }
  if (std::isnan(v.min))
    std::snprintf(buffer, size, "%s = %.17g: refused (%s)", v.field, v.value, v.note);
  else
    std::snprintf(buffer, size, "%s = %.17g: expected within [%.10g, %.10g] %s (%s)", v.field, v.value, v.min,
                  v.max, v.unit, v.note);
  return buffer;
}

}  // namespace dutycycle
