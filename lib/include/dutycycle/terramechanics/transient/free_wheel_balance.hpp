#pragma once
// The free wheel's balance of the transient contact (model.md §10): the shear field evaluated at
// a trial wheel speed ω (j = j_next + ω·b per cell, affine in ω within a step), the tread's shear
// moment about the axle it leaves, and the ω at which that moment vanishes.
#include <limits>

#include "dutycycle/terramechanics/transient/transient_contact.hpp"

namespace dutycycle {

/// One evaluation of the field at a trial ω: the balance about the axle F = Σ A·(−G u_x) (the
/// tread's shear moment about the axle, divided by r), its derivative in ω, and the shear moment,
/// mobilisation and longitudinal force that go with it.
struct ShearBalance {
  double F = 0.0, dF = 0.0;
  double shear_Nm = 0.0, mobilised_N = 0.0, capacity_N = 0.0;
  double force_x_N = 0.0;  ///< Σ T·(−G u_x): the shear's force on the tread along the heading
  double d_shear = 0.0, d_mobilised = 0.0, d_force_x = 0.0;  ///< ω-derivatives, to follow a last Newton step
};

/// The field's stress and moments at ω over the columns in contact [field_lo, field_hi]. Writes
/// only the state's evaluation workspace (shear_ux … shear_dG).
ShearBalance evaluate_shear(const TransientModel& model, TransientState& state, double omega);

/// What else acts about the axle, and where ω may go.
struct FreeWheelLimits {
  /// The other stresses' moment about the axle divided by r, added to F: 0 for §10's radial normal
  /// stress; Σσ·x·ΔA/r for the scm conventions' vertical one (model.md §14).
  double offset_N = 0.0;
  double lowest_rad_per_s = -std::numeric_limits<double>::infinity();
  double highest_rad_per_s = std::numeric_limits<double>::infinity();
};

/// The free wheel's ω: the root of the monotone increasing balance F(ω) + offset (Newton from
/// `omega`, the last step's, kept inside the bracket it learns, bisection where Newton leaves it);
/// `omega` receives the root. Where no ω within the limits balances the axle (the shear's capacity
/// falls short of the offset) the ω of least moment, the limit it runs into, and `skidding`.
/// Returns the evaluation at ω.
ShearBalance solve_free_wheel(const TransientModel& model, TransientState& state, double& omega, double scale,
                              double total_weight, double displacement_per_omega,
                              const FreeWheelLimits& limits, bool& skidding);

}  // namespace dutycycle
