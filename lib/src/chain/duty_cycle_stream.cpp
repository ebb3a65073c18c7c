#include "dutycycle/chain/duty_cycle_stream.hpp"

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"

namespace dutycycle {

DutyCycleSample DutyCycleStream::step(double t, double wheel_angle) {
  if (started_ && !(t > previous_t_s_))
    throw_data(fmt::format("t_s = {} does not increase (previous sample {} s): time must go forward", t,
                           previous_t_s_));
  // The rod's position within the stops, then its rate from the previous sample's position.
  RodDemand rod = chain_.rod_demand(wheel_angle, 0.0);
  rod.u_dot_m_per_s = started_ ? (rod.u_m - previous_u_m_) / (t - previous_t_s_) : 0.0;
  const DutyCycleSample sample = chain_.at_rod(t, wheel_angle, rod.u_m, rod.u_dot_m_per_s, rod.clamped);
  started_ = true;
  previous_t_s_ = t;
  previous_u_m_ = sample.u_m;
  return sample;
}

}  // namespace dutycycle
