#pragma once
// The rolling resistance of a rigid tread on soil from the horizontal part of its normal stress
// (model.md §14, replacing §10's Bekker R_c in the transient preset). The stress acts along the
// tread's normal, through the axle; per area projected on the ground its horizontal part is
// σ·tan θ = σ·x/√(r² − x²) = −σ·dz_t/dx, pushing the tread back where the tread faces forward and
// forward where it faces back. Over an interval of the lattice with the tread's depth linear
// between its nodes, ∫σ tan θ dx = σ̄·(rise_{j+1} − rise_j) for x > 0 (and its mirror behind): on
// virgin loading k·(z_a^(n+1) − z_b^(n+1))/(n+1), so that a one-sided front arc telescopes to
// Bekker's b·k·s^(n+1)/(n+1), and a wheel sitting in its own symmetric pit gets none.
#include <vector>

#include "dutycycle/terramechanics/transient/vertical_balance.hpp"

namespace dutycycle {

struct NormalStressResistance {
  double force_N = 0.0;      ///< R along −x̂ (positive: against rolling forward)
  double y_moment_Nm = 0.0;  ///< Σ y·dR, so that R's moment about a point (x, y_K) is y_moment − y_K·R
};

/// Over intervals [first_interval, end_interval) of every row (by default all; the stress is 0
/// beyond the balance's active range).
NormalStressResistance normal_stress_resistance(const TreadLattice& lattice,
                                                const std::vector<double>& stress, int first_interval = 0,
                                                int end_interval = -1);

}  // namespace dutycycle
