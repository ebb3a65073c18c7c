#pragma once
// The leading arc a rigid wheel rides on once it has rolled on soil (model.md §10): the soil
// behind the axle is compacted and does not spring back, so the whole load rests on
// θ ∈ [0, θ_f] ahead of the axle, with Bekker's pressure σ_f(θ) = C·(cos θ − cos θ_f)^n.
#include <optional>
#include <string>

#include "dutycycle/model/soil.hpp"
#include "dutycycle/model/tractor.hpp"
#include "dutycycle/terramechanics/contact.hpp"

namespace dutycycle {

struct RollingArc {
  double theta_f_rad = 0.0;              ///< leading-arc angle θ_f
  double sinkage_m = 0.0;                ///< z_f = r(1 − cos θ_f), deeper than the static zs
  double arc_length_m = 0.0;             ///< r sin θ_f: the patch is 0 ≤ x ≤ r sin θ_f
  double pressure_coefficient_Pa = 0.0;  ///< Bekker's C = (k_c/b + k_φ)·r^n, never rescaled
  double exponent_n = 0.0;
};

/// The contact angle θ ∈ (0, 90°] at which sides·b·r·C·I_n(θ) = W (Eq. 3.9; sides = 2: §5's
/// symmetric pit, 1: the one-sided arc), by TOMS 748 on the monotone load integral; nullopt when
/// θ = 90° carries less than W. For a given C (Bekker's, a rescaled one, SCM's k_c/b_eff).
std::optional<double> load_balance_angle(double C, double n, double b, double r, double wheel_load_N,
                                         double sides);

/// θ_f from the one-sided load balance W = b·r·C·I_n(θ_f) (the static Eq. 3.9 over half the
/// arc) with Bekker's C: the minimal imprint is a rule for the tyre at rest and does not apply.
/// Throws Error(data) on a rigid surface (a tyre on asphalt leaves no rut) and when W exceeds
/// what θ_f = 90° carries. `where` prefixes messages.
RollingArc solve_rolling_arc(const Soil& soil, const Tyre& tyre, double wheel_load_N,
                             const std::string& where = "");

/// The arc as a ContactSolution-shaped pressure law, so that contact_pressure_Pa(·, θ) gives
/// σ_f(|θ|) (the caller keeps θ ≥ 0: the arc is one-sided).
ContactSolution rolling_arc_pressure(const RollingArc& arc, double wheel_load_N);

}  // namespace dutycycle
