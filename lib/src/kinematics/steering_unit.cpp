#include "dutycycle/kinematics/steering_unit.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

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
  // u(θw) per side on 17 nodes from straight ahead to the stop, as the root's start.
  constexpr int nodes = 17;
  for (int side : {1, -1}) {
    std::vector<double> angle(nodes), u(nodes), slope(nodes);
    const double stop = side > 0 ? u_max_m_ : u_min_m_;
    for (int k = 0; k < nodes; ++k) {
      const int j = side > 0 ? k : nodes - 1 - k;  // θw rising along the table
      u[j] = stop * k / (nodes - 1);
      angle[j] = wheel_angle_rad(u[j]);
      slope[j] = metres_per_rad(u[j], side);
    }
    guess_[side > 0 ? 0 : 1] = HermiteTable(angle, u, slope);
  }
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
  const int side = wheel_angle > 0 ? 1 : -1;
  const double stop = side > 0 ? u_max_m_ : u_min_m_;
  const double at_stop = wheel_angle_rad(stop);
  if (std::abs(wheel_angle) >= std::abs(at_stop))
    return stop + (wheel_angle - at_stop) * metres_per_rad(stop, side);
  // θw(u) rises on each side: a root from the Hermite table of u(θw), one state of the axle
  // per step giving θw (from the travels) and its slope (from the fed area).
  const auto evaluate = [&](double u, double& angle, double& slope) {
    const AxleState st = axle_->at(u);
    angle = side * metered_volume_m3(*axle_, centre_, st) / displacement_m3_per_rad_;
    slope = fed_chambers(*axle_, st, side).fed_area_m2 / displacement_m3_per_rad_;
  };
  const double lo = side > 0 ? 0.0 : stop, hi = side > 0 ? stop : 0.0;
  return solve_rising(evaluate, wheel_angle, lo, hi, guess_[side > 0 ? 0 : 1](wheel_angle), std::abs(stop));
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
