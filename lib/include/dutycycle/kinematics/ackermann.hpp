#pragma once
// The Ackermann (Jeantaud) condition (model.md §13): with the kingpins t apart and the wheelbase
// ℓ, both front wheels roll about one point on the rear axle's line when
// cot γ_o − cot γ_i = t/ℓ (γ_i the inner, γ_o the outer wheel's hub angle). A trapezoid meets it
// only approximately; its error is the outer angle it gives minus the ideal one.
#include "dutycycle/kinematics/trapezoid_axle.hpp"

namespace dutycycle {

/// The ideal outer angle, γ_o = atan2(sin γ_i, cos γ_i + (t/ℓ)·sin γ_i) (the condition above
/// multiplied by sin γ_i sin γ_o, well-conditioned at γ_i → 0).
double ackermann_outer_angle_rad(double inner_rad, double kingpin_spacing_m, double wheelbase_m);

struct AckermannError {
  double inner_rad = 0.0, outer_rad = 0.0;  ///< magnitudes, the trapezoid's
  double ideal_outer_rad = 0.0;
  double error_rad = 0.0;  ///< outer − ideal outer: > 0 the outer wheel turns too far
};
/// Steering toward `inner` (right: γR = inner angle; left: γL = −inner angle).
AckermannError ackermann_error(const TrapezoidAxle& axle, Side inner, double inner_rad, double wheelbase_m);

}  // namespace dutycycle
