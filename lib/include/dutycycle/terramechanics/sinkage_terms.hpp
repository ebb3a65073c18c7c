#pragma once
// The torque ingredients that depend on the contact only through its sinkage and load, shared
// by the rigid wheel's contact (hub_torque.cpp, model.md §6) and the flexible tyre's flat patch
// (flexible_tyre.cpp, model.md §11): one definition each.
#include "dutycycle/model/tractor.hpp"
#include "dutycycle/terramechanics/hub_torque.hpp"

namespace dutycycle {

/// d = e + (r − z)·tan δ (Eq. 3.17): the contact centre's distance from the kingpin's ground
/// point, z the sinkage of the contact used.
double kingpin_ground_offset_m(const Tractor& tractor, double sinkage_m);

/// Lift amplitude A: paper A = W·d·sin 2δ (Eq. 3.17, M_lift = A·sin(γ/2)); extended
/// A = W·d·sin(2δ)/2 (model.md §6, M_lift = A·sin γ).
double lift_amplitude_Nm(ModelPreset preset, double wheel_load_N, double kingpin_ground_offset_m,
                         double kingpin_angle_rad);

/// Bekker's compaction resistance R_c = b·k·z^(n+1)/(n+1) (model.md §6), written as
/// b·σ(z)·z/(n+1) with σ(z) = k·z^n the pressure at the sinkage: the rigid wheel has it already
/// as its peak pressure σ(0), which saves two pow calls per case.
double compaction_resistance_N(double width_m, double pressure_at_sinkage_Pa, double sinkage_m, double n);

}  // namespace dutycycle
