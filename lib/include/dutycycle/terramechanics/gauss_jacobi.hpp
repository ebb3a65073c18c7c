#pragma once
// Gauss–Jacobi rules for ∫₀¹ x^β f(x) dx: the contact pressure's (θs − θ)^n edge absorbed into
// the weight, so that a fixed handful of nodes integrates the smooth rest to round-off
// (model.md §8).

namespace dutycycle {

/// 10 nodes: the contact integrands' nearest singularity lies at x = 2 (model.md §8), so the
/// error falls like (3 + √8)^(−2N): below 1e-17 of the integral at N = 10 for every n in [0, 2].
inline constexpr int gauss_jacobi_nodes = 10;
/// The node arrays hold 12: two more nodes at x = 1/2 with weight 0, so that the node loops run
/// in whole vectors (2 or 4 lanes) without a scalar remainder.
inline constexpr int gauss_jacobi_lanes = 12;

struct GaussJacobiRule {
  double beta = 0.0;
  double x[gauss_jacobi_lanes] = {};  ///< nodes in (0, 1), ascending (then the padding)
  double w[gauss_jacobi_lanes] = {};  ///< weights: Σ w = 1/(β + 1) (the padding's are 0)
};

/// The rule for weight x^β, β > −1. For β ∈ [0, 2] (every admissible Bekker n) it is summed
/// from tabulated Chebyshev series in ln(1 + β) (quadrature_rules.py: 16 pieces, 10 terms),
/// about 400 multiply-adds; otherwise by Golub–Welsch from the Jacobi recurrence (Eigen's
/// tridiagonal eigensolver). The last rule is kept per thread: the reference stays valid until a rule for
/// another β is asked for on the same thread.
const GaussJacobiRule& gauss_jacobi_rule(double beta);

/// The same rule by Golub–Welsch for any β > −1, without the table or the cache (the tests
/// compare the two).
GaussJacobiRule gauss_jacobi_rule_by_eigensolve(double beta);

}  // namespace dutycycle
