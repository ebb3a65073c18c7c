#include "dutycycle/terramechanics/vehicle_motion.hpp"

#include <cmath>

namespace dutycycle {

double vehicle_yaw_rate(const VehicleGeometry& g, double V, double gamma_R, double gamma_L) {
  return V * std::tan(0.5 * (gamma_R + gamma_L)) / g.wheelbase_m;
}

WheelMotion wheel_motion(const VehicleGeometry& g, WheelSide side, double V, double Omega, double gamma,
                         double gamma_rate) {
  // K − O_rear = (ℓ, s·t/2); with y to the right, ẑ × (a, b) = (−b, a) turns x toward y.
  const double Ky = side_sign(side) * g.front_track_m / 2.0;
  WheelMotion m;
  m.hub_angle_rad = gamma;
  m.hub_rate_rad_per_s = gamma_rate;
  m.kingpin_velocity_x_m_per_s = V - Omega * Ky;
  m.kingpin_velocity_y_m_per_s = Omega * g.wheelbase_m;
  m.vehicle_yaw_rate_rad_per_s = Omega;
  m.vehicle_speed_m_per_s = V;
  return m;
}

std::array<WheelMotion, 2> axle_wheel_motions(const VehicleGeometry& g, double V, double gamma_R,
                                              double gamma_L, double gamma_dot_R, double gamma_dot_L) {
  const double Omega = vehicle_yaw_rate(g, V, gamma_R, gamma_L);
  return {wheel_motion(g, WheelSide::right, V, Omega, gamma_R, gamma_dot_R),
          wheel_motion(g, WheelSide::left, V, Omega, gamma_L, gamma_dot_L)};
}

}  // namespace dutycycle
