#pragma once
// Steering-linkage kinematics in closed form (model.md §3; paper Eq. 3.2–3.5).
#include <string>

#include "dutycycle/kinematics/end_stops.hpp"
#include "dutycycle/kinematics/hub_kinematics.hpp"
#include "dutycycle/model/tractor.hpp"

namespace dutycycle {

/// One side's planar slider-crank: A = (a cos α, a sin α), B = (s, h), |AB| = l.
struct SliderCrank {
  double a = 0.0;  ///< crank OA, m
  double l = 0.0;  ///< tie rod AB, m
  double h = 0.0;  ///< cylinder-axis offset, m

  /// s(α) = a cos α + √(l² − (h − a sin α)²) (Eq. 3.4). NaN-free only where |h − a sin α| ≤ l.
  double slider_position(double alpha) const;
  /// β(α) = acos((h − a sin α)/l), the tie-rod angle from the y axis (Eq. 3.5).
  double tie_rod_angle(double alpha) const;
  /// ds/dα = a cos(α + β)/sin β (model.md §3: the sign of virtual work, not Eq. 3.6's cos(β − α)).
  double ds_dalpha(double alpha) const;
  /// d²s/dα², from differentiating Eq. 3.4 twice.
  double d2s_dalpha2(double alpha) const;
  /// The crank angle for a slider position: α = ψ + branch·acos(K/R) with
  /// s cos α + h sin α = K = (s² + h² + a² − l²)/(2a), R = √(s² + h²), ψ = atan2(h, s).
  /// Returns false (and leaves alpha alone) where |K| ≥ R: the linkage cannot reach s.
  bool crank_angle(double s, int branch, double& alpha) const;
  /// The branch (+1 or −1) of crank_angle that passes through α.
  int branch_through(double alpha) const;
};

/// Both sides at one rod position u (m, from centre; u > 0 toward the right wheel): the hubs
/// (HubKinematics) and the slider-cranks' own angles.
struct AxleKinematicState : HubKinematics {
  double alpha_R_rad = 0.0, alpha_L_rad = 0.0;  ///< crank angles
  double beta_R_rad = 0.0, beta_L_rad = 0.0;    ///< tie-rod angles (Eq. 3.5)
};

/// The axle's closed-form kinematics: s_R = s0 − u, s_L = s0 + u; γR = α_R − α0,
/// γL = −(α_L − α0) (model.md §3). Construction checks that the linkage reaches every rod
/// position of the stroke without toggling (cos(α + β) ≠ 0) and throws Error(data) otherwise.
class AxleKinematics {
 public:
  AxleKinematics(const SteeringLinkage& linkage, double stroke_m, const std::string& where = "");

  const SliderCrank& crank() const { return crank_; }
  double straight_ahead_crank_angle() const { return alpha0_; }
  double centred_slider_position() const { return s0_; }  ///< s0 = s(α0)
  double half_stroke() const { return stops_.half_stroke_m(); }
  const EndStops& end_stops() const { return stops_; }

  /// State at rod position u; throws Error(data) naming u beyond the end stops.
  AxleKinematicState at(double u_m) const;
  /// Rod position for a right-hub angle γR (the closed-form inverse); throws Error(data) if
  /// γR is outside the angles the stroke reaches.
  double u_from_gamma_R(double gamma_R_rad) const;
  /// Crank angle of a side for slider position s (branch through α0).
  double alpha_at(double s) const;

 private:
  SliderCrank crank_;
  double alpha0_ = 0.0, s0_ = 0.0;
  EndStops stops_;
  int branch_ = 1;
};

}  // namespace dutycycle
