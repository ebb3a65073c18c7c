#pragma once
// The vertical balance of a rigid tread on soil with memory (model.md §14): the sinkage s is the
// root of Σ σ·ΔA = W over the tread's footprint, σ per area projected on the ground (the vertical
// part of a stress along the tread's normal). Σσ·ΔA rises monotonically with s, so a Newton step
// from the previous sample's s, kept inside a bracket it learns and replaced by bisection where it
// leaves it, converges in a few evaluations.
//
// The quadrature is a lattice fixed to the tread: nodes x_j = −X + jδ along the heading (x = 0 a
// node), rows across the true width b (each row b/rows wide: the tread's sides are the lattice's
// edges, so every row is covered whole). Each interval [x_j, x_{j+1}] of a row carries the mean
// stress of interval_stress() over the linear tread depth between its nodes.
#include <vector>

#include "dutycycle/terramechanics/transient/soil_loading_law.hpp"

namespace dutycycle {

struct TreadLattice {
  int nodes = 0;              ///< along the heading: nodes − 1 intervals, an even number
  int rows = 0;               ///< across the tread
  double spacing_m = 0.0;     ///< δ
  double row_width_m = 0.0;   ///< b/rows
  std::vector<double> x;      ///< node positions, symmetric about 0
  std::vector<double> rise;   ///< r − √(r² − x²) at the nodes
  std::vector<double> row_y;  ///< row centres
};

/// A lattice over |x| ≤ half_length (rounded up to whole intervals of at most `spacing`) and
/// |y| ≤ b/2. Throws Error(data) for a non-positive size or more than a million intervals.
TreadLattice make_tread_lattice(double radius_m, double width_m, double half_length_m, double spacing_m,
                                int rows);

struct BalanceResult {
  double sinkage_m = 0.0;
  double vertical_force_N = 0.0;  ///< Σ σ·ΔA at the root
  int evaluations = 0;
};

/// Solves Σ σ·ΔA = W for s ∈ (0, max_sinkage], from `start`. `plastic` holds z_p at the lattice's
/// nodes (index row·nodes + j); `stress` receives the intervals' mean σ at the root (index
/// row·(nodes − 1) + j). Throws Error(data) when the footprint cannot carry W at max_sinkage.
BalanceResult solve_vertical_balance(const TreadLattice& lattice, const SoilLoadingLaw& law,
                                     const std::vector<double>& plastic, double wheel_load_N, double start_m,
                                     double max_sinkage_m, std::vector<double>& stress);

}  // namespace dutycycle
