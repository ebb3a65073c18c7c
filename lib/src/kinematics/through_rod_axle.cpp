#include "dutycycle/kinematics/through_rod_axle.hpp"

namespace dutycycle {

ThroughRodAxle::ThroughRodAxle(const SteeringLinkage& linkage, const HydraulicCylinder& cylinder,
                               const std::string& where)
    : kinematics_(linkage, cylinder.stroke_m, where) {
  chambers_ = {cylinder_chambers(cylinder, "")};
}

AxleState ThroughRodAxle::at(double u) const {
  AxleState st;
  static_cast<HubKinematics&>(st) = kinematics_.at(u);  // its own end-stop check and message
  st.cylinder_count = 1;
  st.cylinders[0] = {st.u_m, 1.0, 0.0};
  return st;
}

}  // namespace dutycycle
