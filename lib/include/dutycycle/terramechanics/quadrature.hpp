#pragma once
// The fixed quadrature rules of the contact model (model.md §8), tabulated once in 60-digit
// arithmetic by lib/src/terramechanics/quadrature_rules.py: nothing adaptive, nothing computed
// per case.

namespace dutycycle {

/// An n-node rule on [0, 1]: ∫₀¹ ω(t)·f(t) dt ≈ Σ w[i]·f(x[i]), nodes ascending.
struct FixedRule {
  int size = 0;
  const double* x = nullptr;
  const double* w = nullptr;
};

inline constexpr int max_gauss_legendre_nodes = 32;
inline constexpr int max_gauss_log_nodes = 24;

/// Gauss–Legendre, ω = 1: exact for polynomials of degree 2n − 1. 1 ≤ nodes ≤ 32.
FixedRule gauss_legendre_rule(int nodes);

/// Gauss for the weight ω = −ln t: exact for −ln t times a polynomial of degree 2n − 1, the
/// x² ln x of the extended levers at the contact centre (model.md §8). 1 ≤ nodes ≤ 24.
FixedRule gauss_log_rule(int nodes);

/// The argument t ∈ [−1, 1] of a series tabulated over the whole of v = ln(1 + β), β ∈ [0, 2].
double series_argument(double beta);

/// Σ_k c[k]·T_k(t), Clenshaw's recurrence.
double chebyshev_sum(const double* c, int terms, double t);

/// The tables (quadrature_rules.cpp): the rules of 1, 2, ... nodes one after the other, and
/// Chebyshev series in v = ln(1 + n), n ∈ [0, 2] mapped to [−1, 1] (gauss_jacobi.cpp).
namespace quadrature_tables {
inline constexpr int gauss_jacobi_nodes = 10;
inline constexpr int gauss_jacobi_pieces = 16;  ///< equal pieces of v = ln(1 + β) ∈ [0, ln 3]
inline constexpr int gauss_jacobi_terms = 10;   ///< Chebyshev terms a piece
inline constexpr double gauss_jacobi_beta_max = 2.0;
extern const double gauss_legendre_x[max_gauss_legendre_nodes * (max_gauss_legendre_nodes + 1) / 2];
extern const double gauss_legendre_w[max_gauss_legendre_nodes * (max_gauss_legendre_nodes + 1) / 2];
extern const double gauss_log_x[max_gauss_log_nodes * (max_gauss_log_nodes + 1) / 2];
extern const double gauss_log_w[max_gauss_log_nodes * (max_gauss_log_nodes + 1) / 2];
extern const double gauss_jacobi_x[gauss_jacobi_pieces][gauss_jacobi_nodes][gauss_jacobi_terms];
extern const double gauss_jacobi_scaled_w[gauss_jacobi_pieces][gauss_jacobi_nodes][gauss_jacobi_terms];
/// ln K(n) of the small-angle load integral K·θs^(2n+1) (contact.cpp), same series variable, to
/// 1e-10 (a first guess).
inline constexpr int small_angle_log_K_terms = 10;
extern const double small_angle_log_K[small_angle_log_K_terms];
}  // namespace quadrature_tables

}  // namespace dutycycle
