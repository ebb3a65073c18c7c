#pragma once
// The plastic sinkage field z_p of one wheel (model.md §14): how deep the soil under and around the
// tyre has already been pressed, on a square grid that follows the wheel.
//
// The grid is fixed on the ground between re-maps: a node IS a soil element and its value its
// own history (Lagrangian). When the contact (plus a band of two cells) comes within half a margin
// of the grid's edge, the grid follows the wheel: by a shift of whole cells that brings C back to
// its centre (a copy, exact), or, where the wheel has turned so far in the grid that a shift does
// not cover it, by a bilinear re-map onto the wheel's frame. Soil that enters the grid is
// undisturbed (z_p = 0), soil that leaves it is forgotten. Why not a semi-Lagrangian step every
// sample as the shear field j: z_p has creases and walls (a pit's rim, the rut's sides, the
// crease a pivot leaves), and bilinear interpolation at the small fraction of a cell the soil
// moves per sample diffuses like first-order upwind; even one bilinear re-map per 0.24 m moved
// cost 0.8 % of a pivot's rolling resistance on 2 cm cells (fertile loam, d = 0.30 m, 30°).
//
// Extent (the margin, model.md §14): the footprint the tread can reach (|x| ≤ x_f, |y| ≤ b/2) plus
// a margin along the heading (default one static patch length L_s: a pivot about an offset
// kingpin rolls the wheel back by d·Δψ, 0.16 m over 30° at d = 0.30 m, and the return of a
// lock-to-lock must find its pit; a reversal finds the rut it left within L_s) and across
// (default a tyre width: a 30° pivot swings the footprint's corners 0.04–0.2 m sideways). The
// rows are aligned with the tread's sides at each re-map (b a whole number of cells).
#include <cstdint>
#include <vector>

#include "dutycycle/terramechanics/transient/soil_trace.hpp"
#include "dutycycle/terramechanics/transient/vertical_balance.hpp"

namespace dutycycle {

struct SinkageMemoryGrid {
  double cell_m = 0.0;                   ///< h, square cells
  int nx = 0, ny = 0;                    ///< cells along the heading and across
  double half_length_m = 0.0;            ///< X: centres at x_i = −X + (i + ½)h
  double half_width_m = 0.0;             ///< Y: centres at y_k = −Y + (k + ½)h
  double radius_m = 0.0;                 ///< r of the tread
  double tread_half_width_m = 0.0;       ///< b/2
  double footprint_half_length_m = 0.0;  ///< x_f: the tread never reaches beyond
  double margin_along_m = 0.0, margin_across_m = 0.0;
};

/// Throws Error(data) for a non-positive size or a grid of more than a million cells.
SinkageMemoryGrid make_sinkage_memory_grid(double radius_m, double width_m, double footprint_half_length_m,
                                           double margin_along_m, double margin_across_m, int cells_across);

/// The field and the map from the wheel's frame now into the grid's frame. Two values per centre
/// (index i·ny + k), so that z_p's edges are placed between centres to second order:
/// - the pressed region's level set: the signed distance (positive inside, clipped to two cells)
///   of the union of every footprint the tread has pressed. A rut's side is a step in z_p;
///   bilinear z_p alone would smear it over a cell and count soil beside a wall as half pressed,
///   an error first order in the cell (measured: 0.85 % of a 30° pivot's sinkage on 2 cm cells);
/// - the depth: z_p inside the pressed region; beside it, within two cells, the (negative where
///   the tread is above the surface) extension of the tread's depth that last passed there, so
///   that the front rim, where z_p meets the surface, and a wall interpolate smoothly.
/// z_p at a point: the interpolated depth where the interpolated level set is positive, else 0.
struct SinkageMemory {
  std::vector<double> depth_m, inside_m;
  std::vector<double> next_depth, next_inside;  ///< the re-map's buffers
  RigidMap wheel_to_grid;
  RigidMap last_trace;  ///< the last step's soil_trace_back: where a wheel-frame point was before it
  int remaps = 0;       ///< times the grid followed the wheel
  int rotations = 0;    ///< of them, bilinear re-maps
  /// max |depth| the field has held (a running bound: z_p interpolated anywhere is at most 1.5
  /// times it, the magnitudes of the interpolation's weights summing to at most 1.5 — the
  /// quadratic's 1.25, the concave-only one's linear 1 + |t| — at half a cell).
  double depth_bound_m = 0.0;
  /// memory_values_on_lattice's cache of the profile term G = depth + rise(x_n) per centre, valid
  /// where profile_stamp equals stamp; stamp changes whenever the map or the field does. (The
  /// quadratics through each centre are not cached: the lattice's rows, two cells apart, share
  /// none.) A cache, not state: a state written out and read back (the FMU's state bytes) needs
  /// none of it, and must not read stamp back (it only grows, so that no entry cached before can
  /// pass for one of the field read back; follow_wheel() and press() move it on before the next
  /// read).
  std::vector<double> profile;
  std::vector<std::uint64_t> profile_stamp;
  std::uint64_t stamp = 1;
};

SinkageMemory make_sinkage_memory(const SinkageMemoryGrid& grid);

/// §5's pit (model.md §14's start): z_p = zs − (r − √(r² − x²)) over |x| ≤ x_s, |y| ≤ b/2 (the
/// tread's own profile at the static sinkage zs over the static contact), 0 elsewhere (press()
/// at zs on undisturbed soil); the grid in the wheel's frame.
void start_in_pit(const SinkageMemoryGrid& grid, SinkageMemory& memory, double static_sinkage_m,
                  double static_half_length_m);

/// The field's value at wheel-frame point (x, y), bilinear between the four centres around it:
/// z_p inside the pressed region; outside it a value ≤ 0 (undisturbed soil: the tread's
/// extension near the rim, so that a lattice interval across the rim sees a linear depth — a
/// profile clamped at 0 and interpolated would push the rim half a cell outward, over the
/// tread, where the stiff unloading law (K_e·Δz) then drops the edge's stress: 0.8 % of the
/// clay's static sinkage on 2 cm cells).
double memory_value_at(const SinkageMemoryGrid& grid, const SinkageMemory& memory, double x_m, double y_m);

/// memory_value_at at nodes [begin, end) of every row of a tread lattice, into out (row·nodes + j):
/// the same values, with each centre's profile term computed once until the map or the field
/// changes (a lattice of four intervals per cell asks for each centre's about two dozen times).
void memory_values_on_lattice(const SinkageMemoryGrid& grid, SinkageMemory& memory,
                              const TreadLattice& lattice, int begin, int end, std::vector<double>& out);

/// An upper bound of z_p anywhere in the field (1.5 × depth_bound_m).
double plastic_bound(const SinkageMemory& memory);

/// z_p = max(0, memory_value_at).
double plastic_sinkage_at(const SinkageMemoryGrid& grid, const SinkageMemory& memory, double x_m, double y_m);

/// Moves the wheel over the ground by one step of the soil's motion (held over dt); the grid
/// follows when the contact of a tread `sinkage_m` deep comes within half a margin of its edge.
/// Returns true when it did.
bool follow_wheel(const SinkageMemoryGrid& grid, SinkageMemory& memory, const SoilMotion& motion, double dt_s,
                  double sinkage_m);

/// The accepted state of a sample: every node under the tread (|y| ≤ b/2 in the wheel frame)
/// that the tread, s deep, presses deeper than before takes z_p = z_t (virgin compression is
/// plastic, model.md §14) — where the node's path over the last step crossed under the axle, the
/// sinkage there (interpolated from the last sample's s_before); an undisturbed node within two
/// cells of the contact's edge takes the tread's (negative) extension.
void press(const SinkageMemoryGrid& grid, SinkageMemory& memory, double sinkage_m, double sinkage_before_m,
           bool crossings_only = false);
/// With crossings_only (before a sample's balance, at the last sinkage for both): only the nodes
/// whose path over the step crossed under the axle, which the tread pressed on its way, before
/// the balance asks what they carry — else a strip of half the step behind the lowest point
/// would still be virgin and carry k·s^n (233 N per cm of step on moist heavy clay, which
/// stopped a K_e → ∞ roll 2 % short of the arc at 1 cm per sample).

}  // namespace dutycycle
