#pragma once
// The steering trapezoid's four-bar (model.md §13): knuckle arms A_R, A_L about the kingpins
// O_R, O_L joined by a track rod of length t. For a known right hub angle γR, A_L lies on the
// circle of radius r_L about O_L at distance t from A_R: with w = A_R − O_L, W = |w| and
// K = (r_L² + W² − t²)/(2 r_L), the arm's polar angle is θ = atan2(w) ± acos(K/W), on the branch
// through straight ahead (closed form; the same with the sides swapped). |K| ≥ W: out of reach.
// With n = A_R − A_L and A' = dA/dγ, implicit differentiation of |n|² = t² gives
//   g' = dγL/dγR = (n·A_R')/(n·A_L'),
//   g'' = (|A_R' − g'A_L'|² + n·A_R'' − g'²·n·A_L'')/(n·A_L').
// The four-bar toggles where the track rod lines up with an arm (n·A' = 0).
#include "dutycycle/kinematics/knuckle_point.hpp"

namespace dutycycle {

class TrackRodClosure {
 public:
  explicit TrackRodClosure(const SteeringTrapezoid& trapezoid);

  /// The other knuckle's hub angle, on the branch through straight ahead. False, leaving
  /// gamma_other alone, where the track rod cannot reach the other arm.
  bool other_angle(Side known, double gamma_known_rad, double& gamma_other_rad) const;

  struct Derivatives {
    double dgL_dgR = 0.0;    ///< g'
    double d2gL_dgR2 = 0.0;  ///< g''
    /// (n·A')/(|n|·r) per side: the sine of the angle between the track rod and that arm
    /// (the four-bar's transmission); zero where they line up.
    double transmission_R = 0.0, transmission_L = 0.0;
  };
  Derivatives derivatives(double gamma_R_rad, double gamma_L_rad) const;

  const KnucklePoint& arm(Side side) const { return arm_[static_cast<int>(side)]; }
  double track_rod_length() const { return t_; }

 private:
  KnucklePoint arm_[2];
  double t_ = 0.0;
  int branch_[2] = {1, 1};  ///< per unknown side
  bool solve(int known, double gamma_known, int branch, double& gamma_other) const;
};

}  // namespace dutycycle
