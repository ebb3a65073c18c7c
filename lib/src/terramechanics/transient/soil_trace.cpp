#include "dutycycle/terramechanics/transient/soil_trace.hpp"

#include <cmath>

namespace dutycycle {

RigidMap soil_trace_back(const SoilMotion& motion, double tau) {
  const double alpha = motion.yaw_rate_rad_per_s * tau;
  double sinc, cosc;  // sin α/α and (1 − cos α)/α, by their series where α → 0
  if (std::abs(alpha) < 1e-4) {
    const double a2 = alpha * alpha;
    sinc = 1.0 - a2 / 6.0;
    cosc = alpha / 2.0 * (1.0 - a2 / 12.0);
  } else {
    sinc = std::sin(alpha) / alpha;
    const double h = std::sin(alpha / 2.0);
    cosc = 2.0 * h * h / alpha;
  }
  const double vx = motion.centre_velocity_x_m_per_s, vy = motion.centre_velocity_y_m_per_s;
  return {std::cos(alpha), std::sin(alpha), tau * (sinc * vx - cosc * vy), tau * (cosc * vx + sinc * vy)};
}

RigidMap compose(const RigidMap& a, const RigidMap& b) {
  return {a.c * b.c - a.s * b.s, a.s * b.c + a.c * b.s, a.x(b.tx, b.ty), a.y(b.tx, b.ty)};
}

SoilMotion soil_motion(const WheelMotion& motion, double kingpin_y, double dt) {
  const double yaw_rate = motion.vehicle_yaw_rate_rad_per_s + motion.hub_rate_rad_per_s;  // ψ̇ = Ω + γ̇
  const double gamma_mid = motion.hub_angle_rad - motion.hub_rate_rad_per_s * dt / 2.0;
  const double cg = std::cos(gamma_mid), sg = std::sin(gamma_mid);
  const double vkx = cg * motion.kingpin_velocity_x_m_per_s + sg * motion.kingpin_velocity_y_m_per_s;
  const double vky = -sg * motion.kingpin_velocity_x_m_per_s + cg * motion.kingpin_velocity_y_m_per_s;
  // C − K = (0, −kingpin_y); ẑ × (a, b) = (−b, a)
  return {vkx + yaw_rate * kingpin_y, vky, yaw_rate};
}

}  // namespace dutycycle
