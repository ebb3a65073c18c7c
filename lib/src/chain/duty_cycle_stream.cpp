#include "dutycycle/chain/duty_cycle_stream.hpp"

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"

namespace dutycycle {

DutyCycleSample DutyCycleStream::step(double t, double wheel_angle) {
  if (!follows(t))
    throw_data(fmt::format("t_s = {} does not increase (previous sample {} s): time must go forward", t,
                           previous_t_s_));
  // The rod's position within the stops, then its rate from the previous sample's position.
  const RodDemand rod = chain_.rod_demand(wheel_angle, 0.0);
  return step_at_rod(t, wheel_angle, rod.u_m, rod.clamped);
}

DutyCycleSample DutyCycleStream::step_at_rod(double t, double wheel_angle, double u, bool clamped) {
  const double u_dot = started_ ? (u - previous_u_m_) / (t - previous_t_s_) : 0.0;
  const DutyCycleSample sample = chain_.at_rod(t, wheel_angle, u, u_dot, clamped);
  started_ = true;
  previous_t_s_ = t;
  previous_u_m_ = sample.u_m;
  return sample;
}

}  // namespace dutycycle
