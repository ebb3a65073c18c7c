#include "dutycycle/kinematics/through_rod_axle.hpp"

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"

namespace dutycycle {

ThroughRodAxle::ThroughRodAxle(const SteeringLinkage& linkage, const HydraulicCylinder& cylinder,
                               const std::string& where)
    : kinematics_(linkage, cylinder.stroke_m, where) {
  if (!cylinder.through_rod)
    throw_data(fmt::format(
        "{}a through-rod axle's cylinder pushes both tie rods and needs a rod through both ends, "
        "but the bench's steering cylinder ({}) is differential (its /steering_cylinder/through_rod "
        "is false; share/doc/model.md section 13)",
        message_prefix(where), cylinder.model));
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
