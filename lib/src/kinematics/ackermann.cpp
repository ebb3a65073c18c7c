#include "dutycycle/kinematics/ackermann.hpp"

#include <cmath>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"

namespace dutycycle {

double ackermann_outer_angle_rad(double inner, double t, double ell) {
  return std::atan2(std::sin(inner), std::cos(inner) + t / ell * std::sin(inner));
}

AckermannError ackermann_error(const TrapezoidAxle& axle, Side inner, double inner_rad, double ell) {
  if (!(ell > 0)) throw_data(fmt::format("wheelbase {} m: expected a positive length", ell));
  AckermannError e;
  e.inner_rad = inner_rad;
  double outer = 0.0;
  const bool right = inner == Side::right;
  if (!axle.closure().other_angle(inner, right ? inner_rad : -inner_rad, outer))
    throw_data(fmt::format("inner hub angle {} rad is beyond the track rod's reach", inner_rad));
  e.outer_rad = right ? outer : -outer;
  e.ideal_outer_rad = ackermann_outer_angle_rad(inner_rad, axle.kingpin_spacing(), ell);
  e.error_rad = e.outer_rad - e.ideal_outer_rad;
  return e;
}

}  // namespace dutycycle
