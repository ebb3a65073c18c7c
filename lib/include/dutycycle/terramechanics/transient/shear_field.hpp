#pragma once
// The shear-displacement field j of the transient contact (model.md §10, "Slip and field",
// "Scheme"): one semi-Lagrangian sub-step. The soil's exact trace back over the step, the old
// field interpolated there (bilinear plus curvature, the fresh layers at faces where soil enters),
// rotated into the new frame, plus the tread's slip v_s·dt at mid-step for ω = 0 and its
// ω-derivative b per cell, so that j = j_next + ω·b is affine in the free wheel's ω.
#include "dutycycle/terramechanics/transient/transient_contact.hpp"

namespace dutycycle {

/// One sub-step's motion in the wheel frame, the inputs held: ψ̇ = Ω + γ̇, v_K turned into the
/// wheel frame at mid-step and v_C = v_K + ψ̇ ẑ × (C − K).
struct WheelFrameMotion {
  double yaw_rate = 0.0, vkx = 0.0, vky = 0.0, vcx = 0.0, vcy = 0.0;
  /// Nothing moves over the ground (V = 0, the hub still): no soil enters, the field stands,
  /// and its fresh layers keep the profiles they had (model.md §10, standing still).
  bool at_rest = false;
};

/// The motion of a sub-step of length dt that ends at hub angle γ.
WheelFrameMotion wheel_frame_motion(const TransientModel& model, const WheelMotion& motion, double gamma,
                                    double dt);

/// Advances the field over dt onto the columns now in contact (those with capacity, state
/// col_capacity): j_next and b per cell, the fresh layers, field_lo/field_hi and the contact's
/// stretch along the heading, whose ends lie inside the cells on soil (model.md §14, the wiring).
/// Soil outside the stretch is unsheared. Returns Σ col_axle over the columns (the free wheel's
/// scale).
double advect_shear_field(const TransientModel& model, TransientState& state, const WheelFrameMotion& motion,
                          double dt);

/// The field at the free wheel's ω, j = j_next + ω·b, made the state's.
void settle_shear_field(const TransientModel& model, TransientState& state, double omega);

}  // namespace dutycycle
