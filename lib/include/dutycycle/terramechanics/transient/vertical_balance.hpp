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
  int first_interval = 0, end_interval = 0;  ///< the intervals that can carry stress at the root
};

/// z_p at the lattice's nodes, on demand: the balance asks only for the nodes of the intervals
/// that can carry stress at the sinkages it tries (the tread's reach, see BalanceWorkspace).
class LatticePlasticSource {
 public:
  /// Writes z_p at nodes [begin, end) of every row into plastic (index row·nodes + j).
  virtual void fill(int begin, int end, std::vector<double>& plastic) = 0;

 protected:
  ~LatticePlasticSource() = default;
};

/// The balance's buffers, sized once for a lattice (the step allocates nothing).
///
/// What it saves (model.md §14's numerics, "Cost"): z_t = s − rise(x) is the same in every row,
/// so the loading mean of an interval (two powers of z_t) is computed once per evaluation for all
/// rows, each node's power shared by its two intervals; z_p is the same at every evaluation of
/// one balance, so an unloading interval's mean of k·z_p^n is computed once per balance, and only
/// where it can matter (the stress k·z_p^n − K_e·gap is clipped to 0 wherever the gap exceeds
/// the largest k·z_p^n over K_e). Intervals beyond the tread's reach carry nothing and are never
/// visited: an interval carries stress only where the tread reaches below the surface (loading)
/// or comes within the elastic rebound's reach k·z_max^n/K_e of pressed soil (unloading), so only
/// where its lower node's rise is below s + k·z_max^n/K_e; the active intervals are a symmetric
/// range about x = 0.
struct BalanceWorkspace {
  std::vector<double> plastic;     ///< z_p at the nodes (row·nodes + j), valid over [known_begin, known_end)
  std::vector<double> node_power;  ///< per node: max(z_t, 0)^n at the sinkage last evaluated
  std::vector<double> tread_mean;  ///< per interval: the mean z_t at that sinkage
  std::vector<double> loading_mean, loading_slope;  ///< per interval: the virgin mean at that sinkage
  std::vector<double> plastic_mean;                 ///< per (row, interval): the mean z_p
  std::vector<double> held;            ///< per (row, interval): the mean k·z_p^n, NaN until needed
  std::vector<double> plastic_power;   ///< per (row, node): max(z_p, 0)^n, NaN until needed
  int known_begin = 0, known_end = 0;  ///< the nodes whose z_p this balance has
  double largest_plastic = 0.0;        ///< max(z_p, 0) over them
};

BalanceWorkspace make_balance_workspace(const TreadLattice& lattice);

/// Solves Σ σ·ΔA = W for s ∈ (0, max_sinkage], from `start`. `plastic_source` gives z_p at the
/// lattice's nodes; `plastic_bound_m` bounds z_p anywhere on the lattice (it sets the reach of the
/// elastic rebound beyond the tread's contact). `stress` receives the intervals' mean σ at the
/// root (index row·(nodes − 1) + j; 0 outside [first_interval, end_interval)). Throws Error(data)
/// when the footprint cannot carry W at max_sinkage.
BalanceResult solve_vertical_balance(const TreadLattice& lattice, const SoilLoadingLaw& law,
                                     LatticePlasticSource& plastic_source, double plastic_bound_m,
                                     double wheel_load_N, double start_m, double max_sinkage_m,
                                     BalanceWorkspace& workspace, std::vector<double>& stress);

}  // namespace dutycycle
