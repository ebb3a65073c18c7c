#pragma once
// One wheel's sinkage on soil that remembers (model.md §14): the plastic sinkage field under and
// around the tyre (sinkage_memory.hpp), the rigid tread (tread_depth.hpp), SCM's loading and
// unloading law (soil_loading_law.hpp), the vertical balance solved every sample
// (vertical_balance.hpp) and the rolling resistance from the horizontal part of the normal stress
// (normal_stress_resistance.hpp). Split as a const model and a mutable state; step_sinkage()
// never allocates. Deformable soils only: a rigid surface keeps §10's static patch.
#include <optional>
#include <string>
#include <vector>

#include "dutycycle/model/soil.hpp"
#include "dutycycle/model/tractor.hpp"
#include "dutycycle/terramechanics/contact.hpp"
#include "dutycycle/terramechanics/transient/normal_stress_resistance.hpp"
#include "dutycycle/terramechanics/transient/sinkage_memory.hpp"
#include "dutycycle/terramechanics/transient/soil_loading_law.hpp"
#include "dutycycle/terramechanics/transient/vertical_balance.hpp"

namespace dutycycle {

struct SinkageFieldOptions {
  double unloading_modulus_Pa_per_m = 0.0;  ///< K_e, > 0
  /// The memory's resolution carries the field's discretisation error, the lattice's hardly (model.md
  /// §14, "Numerics": at 1 kHz, 24 → 48 memory cells moved a clay pivot's sinkage 1 %, halving the
  /// lattice's intervals or rows 0.1–0.5 %), so the memory is twice as fine as the lattice's rows.
  int cells_across = 48;  ///< memory cells across the tyre width b (1 cm on the T6.180's 0.48 m)
  int subdivisions = 2;   ///< lattice intervals per memory cell along the heading (5 mm)
  int lattice_rows = 24;  ///< the tread lattice's rows across b (2 cm)
  std::optional<double> margin_along_m;   ///< default: the static contact length L_s
  std::optional<double> margin_across_m;  ///< default: the tyre width b
};

struct WheelSinkageModel {
  SoilLoadingLaw law;
  double radius_m = 0.0, width_m = 0.0;
  double static_sinkage_m = 0.0;      ///< §5's zs, the start
  double static_half_length_m = 0.0;  ///< r sin θs
  /// The deepest sinkage the field reaches: 1.5 × the deeper of §5's pit and the one-sided arc
  /// with this k (a rigid wheel rolled on that soil with K_e → ∞), at most r; deeper is an error.
  double max_sinkage_m = 0.0;
  SinkageMemoryGrid grid;
  TreadLattice lattice;
};

/// Throws Error(data) on a rigid surface, for a K_e or grid out of range. `where` prefixes messages.
WheelSinkageModel make_wheel_sinkage_model(const Soil& soil, const Tyre& tyre, const ContactSolution& contact,
                                           const SinkageFieldOptions& options, const std::string& where = "");

struct WheelSinkageState {
  SinkageMemory memory;
  double sinkage_m = 0.0;
  /// The rate of s over the last sub-step: the next balance's Newton starts from s + rate·Δt.
  double sinkage_rate_m_per_s = 0.0;
  /// The balance's buffers; its `plastic` holds memory_value_at the lattice's nodes (z_p where > 0)
  /// over the nodes the last balance needed, [known_begin, known_end) of every row.
  BalanceWorkspace balance;
  std::vector<double> stress_Pa;  ///< the intervals' mean σ after the last step
  /// k of the loading law for the next steps where > 0 (the scm conventions' k_c/b_eff of the
  /// last sample's patch, model.md §14); else the model's.
  double modulus = 0.0;
};

/// The wheel at rest in §5's pit.
WheelSinkageState make_wheel_sinkage_state(const WheelSinkageModel& model);

struct SinkageOutputs {
  double sinkage_m = 0.0;             ///< s
  double vertical_force_N = 0.0;      ///< Σ σ·ΔA (= W to the balance's tolerance)
  double rolling_resistance_N = 0.0;  ///< along −x̂
  double rolling_resistance_y_moment_Nm = 0.0;
  int evaluations = 0;  ///< of the last sub-step's balance
  int substeps = 0;     ///< balances in the step: one per lattice interval the tread moves
  bool remapped = false;
};

/// Moves the soil by the motion held over dt, solves the balance for W and accepts the state, in
/// sub-steps over which the tread moves at most one lattice interval.
/// Throws Error(data) for a non-finite input, a negative dt or W, or a wheel that sinks past
/// max_sinkage_m.
SinkageOutputs step_sinkage(const WheelSinkageModel& model, WheelSinkageState& state,
                            const SoilMotion& motion, double wheel_load_N, double dt_s);

}  // namespace dutycycle
