#pragma once
// The paper's through-rod axle (model.md §3) behind the SteeringAxle interface: the closed form
// of linkage_kinematics.hpp, unchanged, with the bench's steering cylinder as its actuator
// (u is the rod position; the end stops are ±stroke/2).
#include "dutycycle/kinematics/linkage_kinematics.hpp"
#include "dutycycle/kinematics/steering_axle.hpp"

namespace dutycycle {

class ThroughRodAxle final : public SteeringAxle {
 public:
  ThroughRodAxle(const SteeringLinkage& linkage, const HydraulicCylinder& cylinder,
                 const std::string& where = "");

  LinkageType type() const override { return LinkageType::through_rod; }
  const EndStops& end_stops() const override { return kinematics_.end_stops(); }
  /// The hubs exactly as AxleKinematics::at gives them; one cylinder, the rod (x = u).
  AxleState at(double u_m) const override;
  double u_from_gamma_R(double gamma_R_rad) const override { return kinematics_.u_from_gamma_R(gamma_R_rad); }

  const AxleKinematics& kinematics() const { return kinematics_; }

 private:
  AxleKinematics kinematics_;
};

}  // namespace dutycycle
