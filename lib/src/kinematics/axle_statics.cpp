#include "dutycycle/kinematics/axle_statics.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace dutycycle {

double actuator_force_N(const HubKinematics& st, double M_R, double M_L) {
  return M_R * st.dgamma_R_du + M_L * st.dgamma_L_du;
}

double side_force_N(const SliderCrank& crank, double alpha, double M) {
  const double beta = crank.tie_rod_angle(alpha);
  return -M * std::sin(beta) / (crank.a * std::cos(alpha + beta));
}

Eigen::Matrix3d kingpin_frame_rotation(double gamma, double delta) {
  return (Eigen::AngleAxisd(gamma, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(delta, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace dutycycle
