#pragma once
// How the soil moves through a wheel's frame (model.md §10, §14): a ground point is fixed on the
// ground, so in the wheel frame (origin at the contact centre C, x along the heading, y to the
// right, rotations positive in the +γ sense) it moves with ṗ = −v_C − ψ̇ ẑ × p, ẑ × (a, b) =
// (−b, a). For inputs held over a step the motion is a rigid map, integrated exactly.
#include "dutycycle/terramechanics/vehicle_motion.hpp"

namespace dutycycle {

/// The ground's motion seen from the wheel over one step: C's velocity over ground and the
/// wheel's yaw rate ψ̇ = Ω + γ̇, in the wheel frame, held over the step.
struct SoilMotion {
  double centre_velocity_x_m_per_s = 0.0;
  double centre_velocity_y_m_per_s = 0.0;
  double yaw_rate_rad_per_s = 0.0;
};

/// A rigid map of the plane, q = R·p + t with R = [[c, −s], [s, c]].
struct RigidMap {
  double c = 1.0, s = 0.0, tx = 0.0, ty = 0.0;
  double x(double px, double py) const { return c * px - s * py + tx; }
  double y(double px, double py) const { return s * px + c * py + ty; }
  /// The inverse map: p from q.
  double inverse_x(double qx, double qy) const { return c * (qx - tx) + s * (qy - ty); }
  double inverse_y(double qx, double qy) const { return -s * (qx - tx) + c * (qy - ty); }
};

/// Where the soil element that is at p now was τ ago, as a map of p: the solution of
/// ṗ = −v_C − ψ̇ ẑ × p backward over τ, p(−τ) = R(ψ̇τ)·p + τ·[[sinc, −cosc], [cosc, sinc]]·v_C
/// (sinc = sin α/α, cosc = (1 − cos α)/α, α = ψ̇τ).
RigidMap soil_trace_back(const SoilMotion& motion, double tau_s);

/// a ∘ b: first b, then a.
RigidMap compose(const RigidMap& a, const RigidMap& b);

/// The soil's motion in the wheel frame from the wheel's motion over a sample (model.md §10):
/// v_K turned into the wheel frame at the sample's mid-angle γ − γ̇Δt/2, then
/// v_C = v_K + ψ̇ ẑ × (C − K), K = (0, kingpin_y).
SoilMotion soil_motion(const WheelMotion& motion, double kingpin_y_m, double dt_s);

}  // namespace dutycycle
