#pragma once
// Steering while driving: the transient Janosi–Hanamoto shear of one wheel's contact
// (model.md §10; paper Eq. 3.13) on the plastic sinkage field of model.md §14 (on soil; a rigid
// surface keeps §5's static patch). Split as a const model (the shear grid, the sinkage field's
// model, the wheel's geometry) and a mutable state (the shear-displacement field j, the sinkage
// field, the free wheel's ω, every buffer preallocated): step() advances one sample and never
// allocates.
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
#include "dutycycle/terramechanics/transient/contact_conventions.hpp"
#include "dutycycle/terramechanics/transient/scm_conventions.hpp"
#include "dutycycle/terramechanics/transient/shear_capacity.hpp"
#include "dutycycle/terramechanics/transient/tread_bulldozing.hpp"
#include "dutycycle/terramechanics/transient/wheel_sinkage.hpp"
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
  /// The sinkage field's memory, lattice and margins on a deformable soil (model.md §14; the
  /// defaults are the grid study's). Its K_e is not read here: it is the soil's catalog value.
  SinkageFieldOptions sinkage_field;
};

/// Everything step() reads and never writes.
struct TransientModel {
  WheelSide side = WheelSide::right;
  WheelFreedom wheel = WheelFreedom::rolling;
  ContactConventions conventions = ContactConventions::paper;
  bool rigid = false;  ///< asphalt: the static patch of §5, no sinkage field
  double radius_m = 0.0, width_m = 0.0;
  double shear_modulus_m = 0.0;  ///< K_s
  double omega_eps_rad_per_s = 0.0;
  double kingpin_ground_offset_m = 0.0;  ///< d
  double kingpin_y_m = 0.0;              ///< K's y in the wheel frame, −s·d
  double cos_delta = 1.0;
  TorqueTerms static_terms;  ///< extended, rolling: d, the lift amplitude
  ContactSolution contact;   ///< the static patch (model.md §5), the sinkage field's start

  // The shear grid. Across the width uniform, y_k = −b/2 + (k + ½)h_y. Along the heading
  // uniform and symmetric over |x| ≤ x_b: on a rigid surface the static patch (x_b = r sin θs,
  // every patch edge a cell face: soil enters the patch through faces, where the field vanishes,
  // model.md §10); on soil the sinkage field's lattice, the farthest the tread can reach.
  int nx = 0, ny = 0;
  double half_length_m = 0.0;            ///< x_b
  double inner_half_length_m = 0.0;      ///< = x_b (one uniform segment)
  int inner_cells = 0, outer_cells = 0;  ///< per side: inner_cells + outer_cells = nx/2 (outer_cells = 0)
  double inner_width_m = 0.0, outer_width_m = 0.0, hy = 0.0;
  std::vector<double> x_faces;         ///< nx + 1 faces
  std::vector<double> x, y;            ///< cell centres
  std::vector<double> inv_centre_gap;  ///< 1/(x_{i+1} − x_i)
  /// The divided difference f[x_{i−1}, x_i, x_{i+1}] = a_i f_{i−1} + b_i f_i + c_i f_{i+1}, [3i + ·].
  std::vector<double> curvature_weights;

  /// A rigid surface: per column i the static patch's integrals over one cell of the tread area
  /// r dθ dy (as model.md §6): capacity T = ∫τ dA, first moment X = ∫τ x dA, axle moment
  /// ∫τ cos θ dA (tanh-sinh between the patch edges). Empty on soil.
  std::vector<double> capacity_N, first_moment_Nm, axle_moment_N;
  double rolling_resistance_rigid_N = 0.0;  ///< f_r·W on a rigid surface

  /// On soil: the sinkage field (model.md §14), the map from its lattice's stresses to the
  /// shear cells' capacity, and bulldozing at the tread's depth (off in scm).
  std::optional<WheelSinkageModel> sinkage;
  ShearCapacityMap capacity_map;
  TreadBulldozing bulldozing;
  bool bulldozes = false;
  /// Bekker's k_c and k_φ, for the scm conventions' k = k_c/b_eff + k_φ of each sample's patch.
  double k_c = 0.0, k_phi = 0.0;
};

/// Builds the model of one wheel. Throws Error(data) for a K_s, grid or ω_ε out of range, and on
/// a deformable soil without its elastic unloading modulus K_e. `where` prefixes messages.
TransientModel make_transient_model(const Soil& soil, const Tractor& tractor, const ContactSolution& contact,
                                    WheelSide side, const TransientOptions& options,
                                    const std::string& where = "");

/// The mutable part: the fields and every buffer step() needs.
struct TransientState {
  /// j in the wheel frame at the cell centres, index i·ny + k (field_index()); zero outside the
  /// columns [field_lo, field_hi] that were in contact when it was written.
  std::vector<double> jx, jy;
  int field_lo = 0, field_hi = -1;  ///< the columns in contact when the field was written
  /// The contact's stretch along the heading when the field was written (model.md §14, the
  /// wiring): soil is sheared only inside it, whose ends lie inside the columns on soil.
  double stretch_lo_m = 0.0, stretch_hi_m = 0.0;
  double wheel_speed_rad_per_s = 0.0;  ///< ω of the last step (the next root's start)
  WheelSinkageState sinkage;           ///< on soil: the plastic sinkage field (model.md §14)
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
  /// Per cell: the capacity T, the first moment X and the axle moment of the current contact;
  /// per column the largest T and axle moment of its cells, and per cell the ratios to them (1
  /// on a rigid surface, where every cell of a column is alike).
  std::vector<double> cell_capacity, cell_moment, cell_axle, capacity_ratio, axle_ratio;
  std::vector<double> col_capacity, col_axle, col_bulldozing, capacity_scratch;
  /// The free wheel's evaluation per cell at a trial ω: j, |j|, d|j|/dω, 1/|j|, G and dG/d|j|.
  std::vector<double> shear_ux, shear_uy, shear_q, shear_dq, shear_inv_q, shear_G, shear_dG;
};

TransientState make_transient_state(const TransientModel& model);

/// Index of cell (i, k) in TransientState::jx, jy.
inline int field_index(const TransientModel& model, int i, int k) { return i * model.ny + k; }

struct TransientOutputs {
  double hub_torque_Nm = 0.0;         ///< M = cos δ·(M_sh + M_roll + M_bu) + M_lift, the linkage's, in +γ
  double shear_Nm = 0.0;              ///< M_sh about K
  double rolling_Nm = 0.0;            ///< M_roll: the rolling resistance's moment about K
  double bulldozing_Nm = 0.0;         ///< M_bu
  double lift_Nm = 0.0;               ///< M_lift (extended's exact form)
  double rolling_resistance_N = 0.0;  ///< R along −x̂ (model.md §14; f_r·W on a rigid surface)
  /// The shear's force on the tread along the heading x̂, Σ f_x ΔA over the cells (model.md §10):
  /// a towed wheel's drag is −(this) + R; under the scm conventions (R = 0) it alone.
  double shear_force_x_N = 0.0;
  double sinkage_m = 0.0;  ///< s, the tread's lowest point below the undisturbed surface
  /// Fraction of the available shear that is mobilised: Σ T·(1 − e^{−|j|/K_s}) / Σ T.
  double mobilised_fraction = 0.0;
  double wheel_speed_rad_per_s = 0.0;  ///< ω (0 when locked)
  /// scm conventions: no ω balanced the axle (the shear's capacity fell short of the vertical
  /// normal stress's moment), the wheel skids at the limit of ω in the last sub-step.
  bool skidding = false;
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
