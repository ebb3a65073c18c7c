#pragma once
// Tyre–soil contact of a stationary wheel (model.md §5; paper Eq. 3.7–3.11).
#include <optional>

#include "dutycycle/model/soil.hpp"
#include "dutycycle/model/tractor.hpp"

namespace dutycycle {

/// How θs is found.
struct ContactRequest {
  double wheel_load_N = 0.0;               ///< W on the modelled wheel
  std::optional<double> forced_sinkage_m;  ///< replaces the load balance (a stuck wheel)
};

/// The contact, everything the torque terms need. σ(θ) = C·(cos θ − cos θs)^n.
struct ContactSolution {
  double wheel_load_N = 0.0;
  double theta_s_rad = 0.0;              ///< contact half-angle θs
  double sinkage_m = 0.0;                ///< zs = r(1 − cos θs), Eq. 3.10
  double contact_length_m = 0.0;         ///< L = 2r sin θs
  double pressure_coefficient_Pa = 0.0;  ///< C; (k_c/b + k_φ)·r^n unless rescaled
  double exponent_n = 0.0;               ///< n (0 on a rigid surface)
  double peak_pressure_Pa = 0.0;         ///< σ(0)
  bool minimal_imprint = false;          ///< L was raised to b (or the surface is rigid)
  bool forced_sinkage = false;
  bool rigid = false;
};

/// I_n(θs) = ∫₀^θs (cos θ − cos θs)^n cos θ dθ, so that Eq. 3.9 reads W = 2·b·r·C·I_n(θs).
/// In the variable φ = θs − θ the (θs − θ)^n edge becomes the weight of a 10-node Gauss–Jacobi
/// rule (gauss_jacobi.hpp), so the smooth rest is integrated to round-off. 0 < θs ≤ π/2.
double load_integral(double theta_s_rad, double n);

/// dI_n/dθs from the same nodes as load_integral (model.md §8): the slope Newton's method on the
/// load balance uses.
double load_integral_derivative(double theta_s_rad, double n);

/// σ(θ) = C·(cos θ − cos θs)^n evaluated as C·(2 sin(θs − φ/2) sin(φ/2))^n, φ = θs − |θ|,
/// which keeps full relative precision at the contact edge.
double contact_pressure_Pa(const ContactSolution& contact, double theta_rad);

/// Solves the contact: load balance (Eq. 3.9) for θs ∈ (0, π/2] by Newton's method from the
/// small-angle form, safeguarded by a bracket (model.md §8); the minimal imprint, the rigid
/// surface and forced sinkage of model.md §5.
/// Throws Error(data) if the load exceeds what θs = 90° carries, or a forced sinkage is not in
/// (0, r]. `where` prefixes messages.
ContactSolution solve_contact(const Soil& soil, const Tyre& tyre, const ContactRequest& request,
                              const std::string& where = "");

}  // namespace dutycycle
