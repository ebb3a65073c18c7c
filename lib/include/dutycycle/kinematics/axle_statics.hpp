#pragma once
// Actuator force from the hub torques (model.md §4; paper Eq. 3.6 with the corrected sign).
#include <Eigen/Core>

#include "dutycycle/kinematics/linkage_kinematics.hpp"

namespace dutycycle {

/// F = M_R·dγR/du + M_L·dγL/du by virtual work: M_side is the torque about that hub's kingpin
/// that the linkage supplies in the +γ sense; F > 0 pushes the rod toward +u. For any axle type
/// (model.md §13) F is the generalised force along its coordinate u.
double actuator_force_N(const HubKinematics& state, double M_R_Nm, double M_L_Nm);

/// One side's share in the form of Eq. 3.6 with the sign virtual work requires:
/// F_side = −M·sin β/(a·cos(α + β)) at that side's crank angle α. The sign is the same on both
/// sides: on the right s_R = s0 − u runs against u, on the left γL = −(α_L − α0) does.
double side_force_N(const SliderCrank& crank, double alpha_rad, double M_Nm);

/// Eq. 3.1: R = Rz(γ)·Rx(δ), from the fixed frame to the steered kingpin frame.
Eigen::Matrix3d kingpin_frame_rotation(double gamma_rad, double delta_rad);

}  // namespace dutycycle
