#pragma once
// The chain of model.md §0 evaluated without the library's contact, torque, statics or chain
// code, for tests that check a tool's columns "against a direct evaluation":
//   * torque terms from the long-double reference (reference_model.hpp), which reads the
//     catalogs itself (reference_catalog.hpp);
//   * the per-side torque law of model.md §6 and the direction sign s = tanh(γ̇/ω_ε), typed here;
//   * dγ/du by differences of the hub angles γ(u), not the library's closed-form derivative,
//     and F = Σ M·dγ/du by virtual work (model.md §4).
// Only the hub angles γ(u) come from the library (AxleKinematics positions, which the
// kinematics tests anchor: inverse, mirror symmetry, the independent multibody solve).
#include <cmath>
#include <numbers>
#include <string>

#include "dutycycle/kinematics/linkage_kinematics.hpp"
#include "terramechanics/reference_adapters.hpp"

namespace independent {

using ld = long double;

struct Chain {
  dutycycle::AxleKinematics kinematics;
  dutycycle_ref::Preset preset;
  dutycycle_ref::Terms terms;
  dutycycle_ref::CatalogBench bench;
  ld delta = 0;                                                 ///< kingpin angle
  ld omega_eps = 0.5L * std::numbers::pi_v<long double> / 180;  ///< 0.5°/s (model.md §6)

  /// `load_fraction` of the catalog's front-axle load on the wheel (model.md §2).
  Chain(const std::string& soil_id, const std::string& tractor_id, dutycycle_ref::Preset p, ld load_fraction)
      : kinematics(reference_adapters::tractor_named(tractor_id).linkage,
                   static_cast<double>(
                       dutycycle_ref::read_bench(reference_adapters::bench_path("paper-platform")).stroke_m)),
        preset(p),
        bench(dutycycle_ref::read_bench(reference_adapters::bench_path("paper-platform"))) {
    const dutycycle_ref::Soil& soil = reference_adapters::ref_soil_named(soil_id);
    const dutycycle_ref::CatalogTractor& tractor = reference_adapters::ref_tractor_named(tractor_id);
    const auto contact =
        dutycycle_ref::solve_contact(soil, tractor.wheel, load_fraction * tractor.front_axle_load_N);
    terms = dutycycle_ref::torque_terms(soil, tractor.wheel, contact, p);
    delta = tractor.wheel.delta;
  }

  /// model.md §6 per side: paper M = cos δ·[s·(M_sh + M_bu) + A·sin(γ/2)];
  /// extended M = s·cos δ·(M_sh + M_bu + M_roll) + A·sin γ.
  ld hub_torque_Nm(ld gamma, ld s) const {
    const ld friction = terms.shear + terms.bulldozing + terms.rolling;
    if (preset == dutycycle_ref::Preset::paper)
      return std::cos(delta) * (s * friction + terms.lift_amplitude * std::sin(gamma / 2));
    return s * std::cos(delta) * friction + terms.lift_amplitude * std::sin(gamma);
  }

  /// dγ/du of one side by differences of γ(u) with h = 1e-6 m: central inside the stroke,
  /// three-point one-sided within h of an end stop. Error ~h²·γ'''/6 + ε·γ/h ≈ 1e-10 rad/m
  /// (relative 2e-11 of the ≈ 6 rad/m).
  template <class Gamma>
  ld dgamma_du(Gamma gamma, double u) const {
    const double h = 1e-6, half = kinematics.half_stroke();
    if (u + h > half) return (3 * gamma(u) - 4 * gamma(u - h) + gamma(u - 2 * h)) / (2 * h);
    if (u - h < -half) return (-3 * gamma(u) + 4 * gamma(u + h) - gamma(u + 2 * h)) / (2 * h);
    return (gamma(u + h) - gamma(u - h)) / (2 * h);
  }

  struct Sample {
    ld gamma_R = 0, gamma_L = 0, M_R = 0, M_L = 0, force_N = 0;
  };

  /// The sample at rod position u moving at u̇ (the sign of each hub's motion from γ̇ = γ'·u̇).
  Sample at(double u, double u_dot) const {
    const auto gR = [&](double x) -> ld { return kinematics.at(x).gamma_R_rad; };
    const auto gL = [&](double x) -> ld { return kinematics.at(x).gamma_L_rad; };
    const ld dR = dgamma_du(gR, u), dL = dgamma_du(gL, u);
    Sample s;
    s.gamma_R = gR(u);
    s.gamma_L = gL(u);
    s.M_R = hub_torque_Nm(s.gamma_R, std::tanh(dR * u_dot / omega_eps));
    s.M_L = hub_torque_Nm(s.gamma_L, std::tanh(dL * u_dot / omega_eps));
    s.force_N = s.M_R * dR + s.M_L * dL;
    return s;
  }

  /// Δp = F_resist/A_load with F_resist = sgn(u̇)·F, 0 where the model would need assistance,
  /// clamped at the bench's limit (model.md §7); 0 at rest.
  ld delta_p_Pa(ld force_N, double u_dot) const {
    if (u_dot == 0) return 0;
    const ld p = (u_dot > 0 ? force_N : -force_N) / bench.load_annulus_m2;
    return p < 0 ? 0 : std::fmin(p, bench.pressure_limit_Pa);
  }
};

}  // namespace independent
