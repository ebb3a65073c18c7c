#pragma once
// Steering wheel to actuator (model.md §3, §13): the steering unit meters V per turn into the
// chambers the motion makes grow.
//  - Through-rod axle: one annulus A both ways, u = θw·V/(2π·A); θw > 0 (clockwise) gives u > 0.
//  - Any axle: θw(u) = sgn(u)·2π·V_out(u)/V, V_out(u) the oil metered from straight ahead to u
//    (steering_axle.hpp's metered volume), so dθw/du = 2π·A_fed(u, sgn u)/V. For a differential
//    cylinder this map has a kink at straight ahead (bore one way, annulus the other). It is
//    exact while the axle moves away from straight ahead; moving back, a real unit feeds the
//    other line and the wheel's position relative to the hubs drifts (model.md §13).
#include "dutycycle/core/monotone_inverse.hpp"
#include "dutycycle/kinematics/steering_axle.hpp"
#include "dutycycle/model/bench.hpp"

namespace dutycycle {

class SteeringUnit {
 public:
  /// The bench's steering cylinder, linear (the through-rod axle's actuator).
  explicit SteeringUnit(const Bench& bench);
  /// The bench's steering unit feeding `axle`'s cylinders (the through-rod axle: as above,
  /// bit for bit). The axle must outlive the unit.
  SteeringUnit(const Bench& bench, const SteeringAxle& axle);

  /// u for a wheel angle; beyond an end stop's wheel angle it continues linearly, so that the
  /// stops see a demand beyond them.
  double rod_position_m(double wheel_angle_rad) const;
  double wheel_angle_rad(double u_m) const;
  /// u̇ for a wheel rate at u (at straight ahead the rate's sign picks the side).
  double rod_rate(double wheel_rate_rad_per_s, double u_m) const;
  /// Steering-wheel turns from one end stop to the other (3.78 for the paper's bench).
  double lock_to_lock_turns() const;

 private:
  /// du/dθw at u moving away from straight ahead toward `side` (+1: u > 0).
  double metres_per_rad(double u_m, int side) const;

  double metres_per_rad_ = 0.0;  ///< the linear map (through-rod axle)
  double displacement_m3_per_rad_ = 0.0;
  double u_min_m_ = 0.0, u_max_m_ = 0.0;
  const SteeringAxle* axle_ = nullptr;  ///< set for a trapezoid axle: the map is the oil's
  AxleState centre_;
  HermiteTable guess_[2];  ///< u(θw) toward +u and toward −u, the inverse's start
};

}  // namespace dutycycle
