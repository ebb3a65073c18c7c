#pragma once
// The numerics of the `scm` comparison conventions (model.md §14): SCM's k_c/b_eff with b_eff =
// 2A/P of the loaded patch's outline, its start in §5's rigid pit without the minimal imprint
// (iterated to a fixed point, since the pit's outline sets k), and the moment about the axle of a
// normal stress that acts vertically. For validation against Project Chrono's SCM terrain only.
#include <string>
#include <vector>

#include "dutycycle/model/soil.hpp"
#include "dutycycle/model/tractor.hpp"
#include "dutycycle/terramechanics/contact.hpp"
#include "dutycycle/terramechanics/transient/vertical_balance.hpp"

namespace dutycycle {

/// SCM's Bekker modulus for a patch of effective width b_eff: k = k_c/b_eff + k_φ (Pa/m^n).
inline double scm_modulus(double k_c, double k_phi, double effective_width_m) {
  return k_c / effective_width_m + k_phi;
}

/// b_eff = 2A/P of the loaded patch's outline on the lattice: the intervals with σ̄ > 0 as
/// rectangles δ × b/rows, A their area, P the length of the edges between a loaded interval and
/// an unloaded one (or the lattice's edge). 0 when nothing is loaded.
double loaded_patch_effective_width(const TreadLattice& lattice, const std::vector<double>& stress);

/// §5's rigid pit with SCM's k and without the minimal imprint: θs from W = 2·b·r·C·I_n(θs) with
/// C = (k_c/b_eff + k_φ)·r^n and b_eff = L·b/(L + b) of the pit's rectangle L × b (L = 2r sin θs),
/// iterated to a fixed point. Throws Error(data) when the soil cannot carry W at θs = 90°.
ContactSolution scm_start_contact(const Soil& soil, const Tyre& tyre, double wheel_load_N,
                                  const std::string& where = "");

/// Σ σ̄·x·ΔA over the lattice (N·m): the moment about the axle of the normal stress acting
/// vertically, positive where the front carries more (it brakes a forward roll).
double vertical_stress_axle_moment(const TreadLattice& lattice, const std::vector<double>& stress);

}  // namespace dutycycle
