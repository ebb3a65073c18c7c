#pragma once
// Steering while driving: the transient Janosi–Hanamoto shear of one wheel's contact
// (model.md §10; paper Eq. 3.13). Split as a const model (the grid over the union of the static
// and the rolling patch, the patch tables, the wheel's geometry) and a mutable state (the
// shear-displacement field j, the patch blend λ, the free wheel's ω, every buffer preallocated):
// step() advances one sample and never allocates.
//
// Wheel frame: origin at the contact centre C (under the axle), x along the wheel's heading, y to
// the right, so that rotations about the vertical are positive in the +γ sense (steering right).
// The kingpin's ground point K = (0, −s·d), s = +1 right wheel, −1 left: inboard of C.
#include <optional>
#include <string>
#include <vector>

#include "dutycycle/model/soil.hpp"
#include "dutycycle/model/tractor.hpp"
#include "dutycycle/terramechanics/bulldozing.hpp"
#include "dutycycle/terramechanics/contact.hpp"
#include "dutycycle/terramechanics/hub_torque.hpp"
#include "dutycycle/terramechanics/rolling_arc.hpp"
#include "dutycycle/terramechanics/transient/contact_conventions.hpp"
#include "dutycycle/terramechanics/vehicle_motion.hpp"

namespace dutycycle {

/// Cells of the fixed grid: along the heading over the union of the static and rolling patches
/// (an even number, so that x = 0, where the rolling patch begins, is a cell edge), and across the
/// tyre width. The default comes from the convergence study of model.md §10.
struct TransientGrid {
  int cells_x = 32;
  int cells_y = 16;
};

struct TransientOptions {
  WheelFreedom wheel = WheelFreedom::rolling;
  double shear_deformation_modulus_m = 0.0;  ///< K_s (Janosi–Hanamoto), > 0
  TransientGrid grid;
  /// ω_ε, the regularisation of the direction signs of bulldozing and rolling resistance
  /// (model.md §6); shear has none, its direction comes from the field.
  double omega_eps_rad_per_s = 0.0;
  /// d, the kingpin's ground point's distance from C; by default Eq. 3.17's e + (r − zs)·tan δ.
  std::optional<double> kingpin_ground_offset_m;
  /// The comparison conventions of model.md §14 (paper by default).
  ContactConventions conventions = ContactConventions::paper;
};

/// Everything step() reads and never writes.
struct TransientModel {
  WheelSide side = WheelSide::right;
  WheelFreedom wheel = WheelFreedom::rolling;
  bool rigid = false;  ///< asphalt: the patch stays static (no rut)
  double radius_m = 0.0, width_m = 0.0;
  double shear_modulus_m = 0.0;  ///< K_s
  double omega_eps_rad_per_s = 0.0;
  double kingpin_ground_offset_m = 0.0;  ///< d
  double kingpin_y_m = 0.0;              ///< K's y in the wheel frame, −s·d
  double cos_delta = 1.0;
  TorqueTerms static_terms;      ///< extended, rolling: d, the lift amplitude, the static R_c
  ContactSolution contact;       ///< the static patch (model.md §5)
  RollingArc arc;                ///< the leading arc (zero on a rigid surface)
  double static_length_m = 0.0;  ///< L_s: dλ/dt = ω r / L_s

  // The grid. Across the width uniform, y_k = −b/2 + (k + ½)h_y. Along the heading piecewise
  // uniform and symmetric, so that every patch edge is a cell face: the inner part |x| ≤ x_a
  // (x_a = min(r sin θs, r sin θ_f)) in 2·inner_cells cells, the outer rings x_a ≤ |x| ≤ x_b in
  // outer_cells each (none on a rigid surface or for a locked wheel, where x_b = x_a = r sin θs).
  // Soil enters the patch through faces, where the field vanishes (model.md §10).
  int nx = 0, ny = 0;
  double half_length_m = 0.0;            ///< x_b = max(r sin θs, r sin θ_f)
  double inner_half_length_m = 0.0;      ///< x_a
  int inner_cells = 0, outer_cells = 0;  ///< per side: inner_cells + outer_cells = nx/2
  double inner_width_m = 0.0, outer_width_m = 0.0, hy = 0.0;
  std::vector<double> x_faces;         ///< nx + 1 faces
  std::vector<double> x, y;            ///< cell centres
  std::vector<double> inv_centre_gap;  ///< 1/(x_{i+1} − x_i)
  /// The divided difference f[x_{i−1}, x_i, x_{i+1}] = a_i f_{i−1} + b_i f_i + c_i f_{i+1}, [3i + ·].
  std::vector<double> curvature_weights;

  // Per column i and blend node k (λ_k = k/(blend_nodes − 1), rolling forward; λ < 0 mirrors
  // the columns), integrals over one cell of the tread area r dθ dy (as model.md §6):
  // capacity T = ∫τ dA, first moment X = ∫τ x dA, axle moment ∫τ cos θ dA, τ the shear limit of
  // the blended pressure. Linear in λ where τ is linear in σ: then two nodes are exact.
  int blend_nodes = 1;
  std::vector<double> capacity_N, first_moment_Nm, axle_moment_N;  ///< [k·nx + i]

  // Bulldozing per column, with the depth z = (1 − |λ|)·z_s + |λ|·z_r (z_r the rut's, on both
  // sides of the axle): ∫x R_b(z) dx = D1·[c·Z1 + D2·ρ_a/2·Z2], Z1 and Z2 from these moments.
  HegedusCoefficients hegedus;
  double cohesion_Pa = 0.0, unit_weight_N_per_m3 = 0.0;
  std::vector<double> xz_s, xz_r, xzz_ss, xzz_sr, xzz_rr;  ///< ∫x z dx, ∫x z z' dx per column

  // Rolling resistance: R_c = b·k·z^(n+1)/(n+1) with z and k blended like σ; f_r·W if rigid.
  double rolling_resistance_rigid_N = 0.0;
  double modulus_static = 0.0, modulus_rolling = 0.0;  ///< k = C/r^n of each patch
};

/// Builds the model of one wheel. Throws Error(data) for a K_s, grid or ω_ε out of range, and
/// when the rolling arc cannot carry the load. `where` prefixes messages.
TransientModel make_transient_model(const Soil& soil, const Tractor& tractor, const ContactSolution& contact,
                                    WheelSide side, const TransientOptions& options,
                                    const std::string& where = "");

/// The mutable part: the field and every buffer step() needs.
struct TransientState {
  /// j in the wheel frame at the cell centres, index i·ny + k (field_index()); zero outside the
  /// columns [field_lo, field_hi] that were in contact when it was written.
  std::vector<double> jx, jy;
  double patch_blend = 0.0;            ///< λ ∈ [−1, 1]
  int field_lo = 0, field_hi = -1;     ///< the columns in contact when the field was written
  double wheel_speed_rad_per_s = 0.0;  ///< ω of the last step (the next root's start)
  // Workspace.
  std::vector<double> jx_next, jy_next, bx, by;  ///< during the root: j = j_next + ω·b per cell
  /// Divided second differences of the old field along x and y (= f''/2 for a quadratic), for the
  /// interpolation's curvature term.
  std::vector<double> xx_jx, xx_jy, yy_jx, yy_jy;
  /// Per cell next to a face where soil enters: v_n/(|v_s|·h), so that the fresh layer of the
  /// reconstruction (j = κ s) fills the share |j|·v_n/(|v_s| h) of the cell; 0 elsewhere. With
  /// it, the index of the next cell inward and the share of the way to its centre at which the
  /// cell's inner half has its midpoint.
  std::vector<double> layer, layer_toward;
  std::vector<int> layer_inner;
  std::vector<double> col_capacity, col_moment, col_axle, col_bulldozing;
};

TransientState make_transient_state(const TransientModel& model);

/// Index of cell (i, k) in TransientState::jx, jy.
inline int field_index(const TransientModel& model, int i, int k) { return i * model.ny + k; }

struct TransientOutputs {
  double hub_torque_Nm = 0.0;         ///< M = cos δ·(M_sh + M_roll + M_bu) + M_lift, the linkage's, in +γ
  double shear_Nm = 0.0;              ///< M_sh about K
  double rolling_Nm = 0.0;            ///< M_roll: R_c at C, about K
  double bulldozing_Nm = 0.0;         ///< M_bu
  double lift_Nm = 0.0;               ///< M_lift (extended's exact form)
  double rolling_resistance_N = 0.0;  ///< R_c of the current patch
  double sinkage_m = 0.0;             ///< s, the tread's lowest point below the undisturbed surface
  /// Fraction of the available shear that is mobilised: Σ T·(1 − e^{−|j|/K_s}) / Σ T.
  double mobilised_fraction = 0.0;
  double wheel_speed_rad_per_s = 0.0;  ///< ω (0 when locked)
  double patch_blend = 0.0;            ///< λ after the step
  int substeps = 0;
};

/// Advances the field by dt (s) under the wheel's motion (γ at the end of the sample, γ̇, v_K,
/// Ω constant over it), with sub-steps where the soil would cross more than one cell; returns
/// the torques at the end. Throws ParameterError(wheel) for a locked wheel on a moving vehicle and
/// Error(data) for a non-finite input or a negative dt.
TransientOutputs step(const TransientModel& model, TransientState& state, const WheelMotion& motion,
                      double dt_s);

/// Σ over the cells of τ·(|j| − K_s·(1 − e^{−|j|/K_s}))·ΔA: the energy the Janosi–Hanamoto stress
/// f(j) = −∇G holds in the field (for the energy balance of the tests).
double field_energy_J(const TransientModel& model, const TransientState& state);

}  // namespace dutycycle
