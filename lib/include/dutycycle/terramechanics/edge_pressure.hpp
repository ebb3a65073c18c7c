#pragma once
// The contact pressure's profile σ/C = (cos θ − cos θs)^n (model.md §5) and its integrals over
// the contact with the (θs − θ)^n edge in the weight of a Gauss–Jacobi rule (model.md §8): the
// one place the load balance, the contact pressure and the shear torque take them from.
#include "dutycycle/terramechanics/gauss_jacobi.hpp"

namespace dutycycle {

/// cos θ − cos θs at θ = θs − φ, 0 ≤ φ ≤ 2θs, evaluated as 2 sin(θs − φ/2) sin(φ/2): full relative
/// precision at the contact edge, where the two cosines cancel.
double edge_gap(double theta_s, double phi);

/// The pressure profile (cos θ − cos θs)^n at θ = θs − φ (1 for n = 0).
double edge_profile(double theta_s, double phi, double n);

/// The contact seen from its edge over φ ∈ [0, Φ] (φ = θs − θ), at the nodes of the Gauss–Jacobi
/// rule for the weight φ^n. Every quantity there is smooth in φ, so that
///   ∫₀^Φ (cos θ − cos θs)^n f(θ) dφ = scale·Σ weight[i]·f(θ_i)
/// is exact to round-off for any f analytic on [θs − 2Φ, θs] (model.md §8).
struct EdgeNodes {
  static constexpr int size = gauss_jacobi_lanes;  ///< the rule's nodes and its zero-weight padding
  // Filled by evaluate_edge_nodes (no initialisers: this is the load balance's inner loop).
  double theta_s, end, n;                   ///< θs, Φ, n
  double sin_s, cos_s;                      ///< sin θs, cos θs
  double phi[size];                         ///< φ_i = Φ·x_i
  double sin_mid[size], cos_mid[size];      ///< sin, cos of θs − φ_i/2
  double sin_theta[size], cos_theta[size];  ///< sin, cos of θ_i = θs − φ_i
  /// (cos θ_i − cos θs)/(φ_i sin θs), the profile's smooth factor: in [0.45, 1] for θs ≤ π/2
  double gap_ratio[size];
  double weight[size];  ///< w_i·gap_ratio_i^n
  double scale;         ///< Φ^(n+1)·(sin θs)^n
};

/// The nodes of ∫₀^Φ for 0 < Φ ≤ θs ≤ π/2, with `rule` = gauss_jacobi_rule(n).
void evaluate_edge_nodes(const GaussJacobiRule& rule, double theta_s, double end, EdgeNodes& nodes);

/// The Gauss–Jacobi edge sum ∫₀^Φ (cos θ − cos θs)^n f dφ = scale·Σ weight[i]·f[i], f at the nodes.
double edge_sum(const EdgeNodes& nodes, const double (&f)[EdgeNodes::size]);

/// The profile at points θ_j away from the edge (|θ_j| ≤ θs/2, where cos θ − cos θs ≥ 3/4 of its
/// peak 1 − cos θs), relative to that peak: ((cos θ_j − cos θs)/(1 − cos θs))^n
///   = (1 − sin²(θ_j/2)/sin²(θs/2))^n, given s_j = sin(θ_j/2) and h = sin(θs/2).
void centre_profile(double half_sin_s, double n, const double* half_sin, int count, double* profile);

}  // namespace dutycycle
