#include "dutycycle/kinematics/axle_statics.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace dutycycle {

HubForceShares hub_force_shares(const HubKinematics& st, double M_R, double M_L) {
  return {M_R * st.dgamma_R_du, M_L * st.dgamma_L_du};
}

double actuator_force_N(const HubKinematics& st, double M_R, double M_L) {
  const HubForceShares f = hub_force_shares(st, M_R, M_L);
  return f.right_N + f.left_N;
}

Eigen::Matrix3d kingpin_frame_rotation(double gamma, double delta) {
  return (Eigen::AngleAxisd(gamma, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(delta, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace dutycycle
