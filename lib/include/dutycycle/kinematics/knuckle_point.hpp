#pragma once
// A point fixed to a knuckle, in the axle's plan view (model.md §13): it turns about its
// kingpin O by the hub angle γ, clockwise seen from above, P(γ) = O + Rz(−γ)(P0 − O). Then
// dP/dγ = J(P − O) with J = Rz(−π/2), (x, y) ↦ (y, −x), and d²P/dγ² = −(P − O).
#include <Eigen/Core>

#include "dutycycle/model/trapezoid_linkages.hpp"

namespace dutycycle {

using PlanVector = Eigen::Vector2d;

inline PlanVector plan_vector(const PlanPoint& p) { return {p.x_m, p.y_m}; }

struct KnucklePoint {
  PlanVector kingpin;         ///< O
  PlanVector straight_ahead;  ///< P0

  /// P(γ) − O.
  PlanVector offset(double gamma_rad) const;
  PlanVector at(double gamma_rad) const { return kingpin + offset(gamma_rad); }
  /// dP/dγ from the offset P − O (d²P/dγ² is −offset).
  static PlanVector velocity(const PlanVector& offset) { return {offset.y(), -offset.x()}; }
  double radius() const { return (straight_ahead - kingpin).norm(); }
};

/// The angle from a to b, counter-clockwise positive, in (−π, π].
double angle_between(const PlanVector& a, const PlanVector& b);

}  // namespace dutycycle
