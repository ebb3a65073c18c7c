#pragma once
// What every steering axle gives the chain (model.md §3, §13): both hub angles and their first
// and second derivatives with respect to the axle's generalised coordinate u.
namespace dutycycle {

/// Both hubs at one value of the generalised coordinate u: the actuator's travel from straight
/// ahead, m, > 0 steering right (the rod position for the through-rod axle, model.md §3; a
/// cylinder's travel for the trapezoid axles, §13).
struct HubKinematics {
  double u_m = 0.0;
  double gamma_R_rad = 0.0, gamma_L_rad = 0.0;      ///< hub angles, > 0 steering right
  double dgamma_R_du = 0.0, dgamma_L_du = 0.0;      ///< rad/m
  double d2gamma_R_du2 = 0.0, d2gamma_L_du2 = 0.0;  ///< rad/m²
};

/// Hub angular velocity and acceleration from the coordinate's: γ̇ = γ'·u̇, γ̈ = γ''·u̇² + γ'·ü.
struct HubRates {
  double gamma_dot_R = 0.0, gamma_dot_L = 0.0;    ///< rad/s
  double gamma_ddot_R = 0.0, gamma_ddot_L = 0.0;  ///< rad/s²
};
HubRates hub_rates(const HubKinematics& state, double u_dot, double u_ddot);

}  // namespace dutycycle
