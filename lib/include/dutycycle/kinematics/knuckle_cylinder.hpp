#pragma once
// A cylinder from a fixed base C on the axle beam to a point D of a knuckle (an inverted
// slider-crank, model.md §13), in closed form. With ρ = |D − O|, c = |C − O| and ψ the angle
// from C − O to D − O (ψ = ψ0 − γ as the knuckle turns clockwise by γ):
//   L² = ρ² + c² − 2ρc cos ψ,  dL/dγ = (D − C)·D'/L = −ρc sin ψ/L,
//   d²L/dγ² = (|D'|² − (D − C)·(D − O) − (dL/dγ)²)/L,
// and the inverse γ = ψ0 − sgn(sin ψ0)·acos((ρ² + c² − L²)/(2ρc)). By virtual work a force F
// along the cylinder (> 0 extending) turns the knuckle with M = F·dL/dγ in the +γ sense; the
// cylinder toggles (no lever) where sin ψ = 0, C, O and D in one line.
#include "dutycycle/kinematics/knuckle_point.hpp"

namespace dutycycle {

class KnuckleCylinder {
 public:
  KnuckleCylinder(const PlanVector& kingpin, const PlanVector& base, const PlanVector& rod_end);

  struct Length {
    double L = 0.0;    ///< pin-to-pin, m
    double dL = 0.0;   ///< dL/dγ, m/rad
    double d2L = 0.0;  ///< d²L/dγ², m/rad²
  };
  Length at(double gamma_rad) const;
  double straight_ahead_length() const { return L0_; }
  /// sin ψ at γ: the cylinder's lever about the kingpin, ρc·sin ψ/L, is zero where it vanishes.
  double lever_sine(double gamma_rad) const;
  /// The hub angle at which the pins are L apart (closed form, on the branch through straight
  /// ahead). False, leaving gamma alone, where no pose of the knuckle gives L.
  bool angle(double L, double& gamma_rad) const;

  const PlanVector& base() const { return C_; }
  const KnucklePoint& rod_end() const { return D_; }

 private:
  KnucklePoint D_;
  PlanVector C_;
  double rho_ = 0.0, c_ = 0.0, psi0_ = 0.0, L0_ = 0.0;
};

}  // namespace dutycycle
