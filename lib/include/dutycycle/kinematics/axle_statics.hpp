#pragma once
// Actuator force from the hub torques (model.md §4; paper Eq. 3.6 with the corrected sign).
#include <Eigen/Core>

#include "dutycycle/kinematics/linkage_kinematics.hpp"

namespace dutycycle {

/// Each hub's share of the actuator force, F_side = M_side·dγ_side/du: for the through rod the
/// form of Eq. 3.6 per side with the sign virtual work requires, −M·sin β/(a·cos(α + β)) (model.md
/// §4); for any axle type (§13) that hub's part of the generalised force along u.
struct HubForceShares {
  double right_N = 0.0, left_N = 0.0;
};
HubForceShares hub_force_shares(const HubKinematics& state, double M_R_Nm, double M_L_Nm);

/// F = M_R·dγR/du + M_L·dγL/du by virtual work (the sum of the shares): M_side is the torque
/// about that hub's kingpin that the linkage supplies in the +γ sense; F > 0 pushes the rod
/// toward +u. For any axle type (model.md §13) F is the generalised force along its coordinate u.
double actuator_force_N(const HubKinematics& state, double M_R_Nm, double M_L_Nm);

/// Eq. 3.1: R = Rz(γ)·Rx(δ), from the fixed frame to the steered kingpin frame.
Eigen::Matrix3d kingpin_frame_rotation(double gamma_rad, double delta_rad);

}  // namespace dutycycle
