#pragma once
// How the tractor carries each front wheel's kingpin ground point K while it drives and steers
// (model.md §10). Frames: the vehicle frame has its origin at the rear-axle centre, x forward,
// y to the right; angles and rates about the vertical are positive to the right (the +γ sense
// of model.md §3), so that steering right at V > 0 yaws the vehicle right.
#include <array>

namespace dutycycle {

enum class WheelSide { right, left };

/// +1 for the right wheel, −1 for the left: the sign of its y in the vehicle frame.
constexpr double side_sign(WheelSide side) { return side == WheelSide::right ? 1.0 : -1.0; }

struct VehicleGeometry {
  double wheelbase_m = 0.0;    ///< ℓ, rear axle to front axle
  double front_track_m = 0.0;  ///< t, between the two kingpin ground points
};

/// One wheel's motion over one sample, everything §10's contact needs.
struct WheelMotion {
  double hub_angle_rad = 0.0;               ///< γ at the end of the sample (+ = steered right)
  double hub_rate_rad_per_s = 0.0;          ///< γ̇
  double kingpin_velocity_x_m_per_s = 0.0;  ///< v_K in the vehicle frame: forward
  double kingpin_velocity_y_m_per_s = 0.0;  ///<   and to the right
  double vehicle_yaw_rate_rad_per_s = 0.0;  ///< Ω (+ = yawing right)
  double vehicle_speed_m_per_s = 0.0;       ///< V (signed), kept to refuse a locked wheel that drives
};

/// Ω = V·tan γ̄/ℓ, γ̄ = (γR + γL)/2: Ackermann about the rear axle's centre.
double vehicle_yaw_rate(const VehicleGeometry& geometry, double speed_m_per_s, double gamma_R_rad,
                        double gamma_L_rad);

/// v_K = V·x̂ + Ω ẑ × (K − O_rear), K = (ℓ, ±t/2) (right +, left −).
WheelMotion wheel_motion(const VehicleGeometry& geometry, WheelSide side, double speed_m_per_s,
                         double yaw_rate_rad_per_s, double gamma_rad, double gamma_rate_rad_per_s);

/// Both wheels (right, left) from the vehicle speed and the two hubs' angles and rates.
std::array<WheelMotion, 2> axle_wheel_motions(const VehicleGeometry& geometry, double speed_m_per_s,
                                              double gamma_R_rad, double gamma_L_rad, double gamma_dot_R,
                                              double gamma_dot_L);

}  // namespace dutycycle
