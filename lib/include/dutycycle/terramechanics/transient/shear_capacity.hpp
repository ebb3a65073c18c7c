#pragma once
// The shear capacity of the transient contact's cells from the sinkage field's stresses
// (model.md §14): per shear cell T = Σ τ(σ̄)·ΔA over the tread area the cell covers, its first
// moment X = Σ τ·x·ΔA and its axle moment Σ τ·cos θ·ΔA (the lever of a horizontal stress about
// the axle, divided by r), σ̄ the mean stress of a lattice interval (per projected area, as the
// vertical balance solves it) and τ the shear limit of that σ̄. σ now varies across the width (a
// pivot's corners leave the pit), so the capacity is per cell, not per column.
//
// The shear grid's faces and the lattice's do not coincide in general: each interval is split at
// the shear faces it straddles and each lattice row shares its width with the shear rows it
// overlaps (fractional overlaps, exact for the piecewise-constant σ̄). Per piece the tread area
// is exact for the cylinder, ΔA = r·Δθ·Δy (= Δx·Δy/cos θ as Δx → 0), its first moment
// r²·(cos θ_a − cos θ_b)·Δy and its axle moment Δx·Δy.
#include <algorithm>
#include <vector>

#include "dutycycle/model/soil.hpp"
#include "dutycycle/terramechanics/transient/contact_conventions.hpp"
#include "dutycycle/terramechanics/transient/vertical_balance.hpp"

namespace dutycycle {

/// τ(σ) of model.md §6 (paper: min(μσ, c + σ tan φ)) or SCM's Mohr–Coulomb c + σ tan φ (scm),
/// zero where the soil carries no normal stress.
struct ShearLimit {
  double friction_coefficient = 0.0, cohesion_Pa = 0.0, tan_phi = 0.0;
  bool friction_cap = true;                   ///< the μσ cap of Eq. 3.12 (paper), none in scm
  double operator()(double sigma_Pa) const {  // selects, no branch: a loop of it vectorises
    const double coulomb = cohesion_Pa + sigma_Pa * tan_phi;
    const double tau = friction_cap ? std::min(friction_coefficient * sigma_Pa, coulomb) : coulomb;
    return sigma_Pa > 0.0 ? tau : 0.0;
  }
};

ShearLimit shear_limit(const Soil& soil, ContactConventions conventions);

/// How the lattice overlaps the shear grid, built once with the model.
struct ShearCapacityMap {
  struct Piece {
    int interval = 0, column = 0;
    double area_m = 0.0;           ///< r·Δθ, tread area per unit width
    double first_moment_m2 = 0.0;  ///< ∫x r dθ = r²(cos θ_a − cos θ_b)
    double axle_m = 0.0;           ///< ∫cos θ r dθ = Δx
  };
  struct RowShare {
    int shear_row = 0;
    double width_m = 0.0;  ///< of the lattice row inside the shear row
  };
  std::vector<Piece> pieces;  ///< by interval: interval j's from piece_begin[j] to piece_begin[j + 1]
  std::vector<int> piece_begin;
  std::vector<int> column_end;  ///< past column i's last piece (they run along x: a column's are consecutive)
  std::vector<RowShare> shares;  ///< per lattice row, from share_begin[row] to share_begin[row + 1]
  std::vector<int> share_begin;
  int columns = 0, shear_rows = 0, lattice_rows = 0, intervals = 0;
  ShearLimit limit;
};

/// The map for shear faces x_faces (ascending, within the lattice's span) and shear_rows rows
/// across the tread width.
ShearCapacityMap make_shear_capacity_map(const TreadLattice& lattice, double radius_m,
                                         const std::vector<double>& x_faces, int shear_rows, double width_m,
                                         const ShearLimit& limit);

/// Per shear cell (index column·shear_rows + row) T, X and the axle moment from the intervals'
/// mean stresses (index row·intervals + j, WheelSinkageState::stress_Pa). `scratch` holds
/// 3·columns + intervals values.
void shear_capacity(const ShearCapacityMap& map, const std::vector<double>& stress,
                    std::vector<double>& capacity_N, std::vector<double>& first_moment_Nm,
                    std::vector<double>& axle_N, std::vector<double>& scratch);

}  // namespace dutycycle
