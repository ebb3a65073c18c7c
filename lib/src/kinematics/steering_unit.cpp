#include "dutycycle/kinematics/steering_unit.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace dutycycle {

SteeringUnit::SteeringUnit(const Bench& bench)
    : metres_per_rad_(bench.steering_unit_displacement_m3_per_rev /
                      (2.0 * std::numbers::pi * bench.steering_cylinder.annulus_area_m2())),
      u_min_m_(-bench.steering_cylinder.stroke_m / 2.0),
      u_max_m_(bench.steering_cylinder.stroke_m / 2.0) {}

SteeringUnit::SteeringUnit(const Bench& bench, const SteeringAxle& axle)
    : displacement_m3_per_rad_(bench.steering_unit_displacement_m3_per_rev / (2.0 * std::numbers::pi)),
      u_min_m_(axle.u_min()),
      u_max_m_(axle.u_max()) {
  if (axle.type() == LinkageType::through_rod) {
    // The same expression as the bench's cylinder gives: the axle's one chamber area.
    metres_per_rad_ = bench.steering_unit_displacement_m3_per_rev /
                      (2.0 * std::numbers::pi * axle.chambers()[0].growing_area_m2);
    return;
  }
  axle_ = &axle;
  centre_ = axle.at(0.0);
}

double SteeringUnit::metres_per_rad(double u, int side) const {
  return displacement_m3_per_rad_ / fed_chambers(*axle_, axle_->at(u), side).fed_area_m2;
}

double SteeringUnit::wheel_angle_rad(double u) const {
  if (!axle_) return u / metres_per_rad_;
  const double clamped = std::fmin(std::fmax(u, u_min_m_), u_max_m_);
  const double inside = std::copysign(metered_volume_m3(*axle_, centre_, axle_->at(clamped)), clamped) /
                        displacement_m3_per_rad_;
  return u == clamped ? inside : inside + (u - clamped) / metres_per_rad(clamped, u > 0 ? 1 : -1);
}

double SteeringUnit::rod_position_m(double wheel_angle) const {
  if (!axle_) return wheel_angle * metres_per_rad_;
  if (!std::isfinite(wheel_angle)) return wheel_angle;
  // θw(u) rises monotonically on each side: Newton's method inside a shrinking bracket.
  const double stop = wheel_angle > 0 ? u_max_m_ : u_min_m_;
  const double at_stop = wheel_angle_rad(stop);
  if (std::abs(wheel_angle) >= std::abs(at_stop))
    return stop + (wheel_angle - at_stop) * metres_per_rad(stop, wheel_angle > 0 ? 1 : -1);
  double lo = wheel_angle > 0 ? 0.0 : stop, hi = wheel_angle > 0 ? stop : 0.0;
  double u = wheel_angle / at_stop * stop;
  for (int i = 0; i < 100; ++i) {
    const double f = wheel_angle_rad(u) - wheel_angle;
    if (f == 0.0) return u;
    (f < 0 ? lo : hi) = u;
    double next = u - f * metres_per_rad(u, u != 0 ? (u > 0 ? 1 : -1) : (wheel_angle > 0 ? 1 : -1));
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - u) <= 4 * std::numeric_limits<double>::epsilon() * std::abs(stop)) return next;
    u = next;
  }
  return u;
}

double SteeringUnit::rod_rate(double wheel_rate, double u) const {
  if (!axle_) return wheel_rate * metres_per_rad_;
  const int side = u != 0 ? (u > 0 ? 1 : -1) : (wheel_rate >= 0 ? 1 : -1);
  return wheel_rate * metres_per_rad(u, side);
}

double SteeringUnit::lock_to_lock_turns() const {
  if (!axle_) return (u_max_m_ - u_min_m_) / metres_per_rad_ / (2.0 * std::numbers::pi);
  return (wheel_angle_rad(u_max_m_) - wheel_angle_rad(u_min_m_)) / (2.0 * std::numbers::pi);
}

}  // namespace dutycycle
