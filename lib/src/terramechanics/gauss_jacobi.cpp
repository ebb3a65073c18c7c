#include "dutycycle/terramechanics/gauss_jacobi.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "dutycycle/terramechanics/node_math.hpp"
#include "dutycycle/terramechanics/quadrature.hpp"

namespace dutycycle {
namespace {

namespace tables = quadrature_tables;
static_assert(tables::gauss_jacobi_nodes == gauss_jacobi_nodes);

/// Σ c_k T_k(t) by Clenshaw's recurrence, for every node at once (the loop over the nodes is
/// the inner one, so it vectorises).
DUTYCYCLE_NODE_LOOPS
void chebyshev_sums(const double (&c)[gauss_jacobi_nodes][tables::gauss_jacobi_terms], double t,
                    double (&out)[gauss_jacobi_lanes]) {
  double b1[gauss_jacobi_nodes] = {}, b2[gauss_jacobi_nodes] = {};
  for (int k = tables::gauss_jacobi_terms - 1; k >= 1; --k)
    for (int i = 0; i < gauss_jacobi_nodes; ++i) {
      const double b0 = 2.0 * t * b1[i] - b2[i] + c[i][k];
      b2[i] = b1[i];
      b1[i] = b0;
    }
  for (int i = 0; i < gauss_jacobi_nodes; ++i) out[i] = t * b1[i] - b2[i] + c[i][0];
}

void pad(GaussJacobiRule& rule) {
  for (int i = gauss_jacobi_nodes; i < gauss_jacobi_lanes; ++i) {
    rule.x[i] = 0.5;
    rule.w[i] = 0.0;
  }
}

GaussJacobiRule rule_from_table(double beta) {
  // The piece of v = ln(1 + β) ∈ [0, ln 3] that holds β, and the argument within it.
  const double width = std::log1p(tables::gauss_jacobi_beta_max) / tables::gauss_jacobi_pieces;
  const double v = std::log1p(beta) / width;
  const int piece = std::min(static_cast<int>(v), tables::gauss_jacobi_pieces - 1);
  const double t = 2.0 * (v - piece) - 1.0;
  GaussJacobiRule rule;
  rule.beta = beta;
  chebyshev_sums(tables::gauss_jacobi_x[piece], t, rule.x);
  chebyshev_sums(tables::gauss_jacobi_scaled_w[piece], t, rule.w);
  for (int i = 0; i < gauss_jacobi_nodes; ++i) rule.w[i] /= beta + 1.0;  // the series carry (β + 1)·w
  pad(rule);
  return rule;
}

}  // namespace

GaussJacobiRule gauss_jacobi_rule_by_eigensolve(double beta) {
  // Golub–Welsch for the Jacobi weight (1 − t)^0 (1 + t)^β on [−1, 1], mapped to x = (1 + t)/2.
  constexpr int N = gauss_jacobi_nodes;
  const double b = beta;
  Eigen::VectorXd diagonal(N), off(N - 1);
  for (int k = 0; k < N; ++k) {
    const double s = 2.0 * k + b;
    diagonal(k) = k == 0 ? b / (b + 2.0) : b * b / (s * (s + 2.0));
    if (k + 1 < N) {
      const double j = k + 1.0, t = 2.0 * j + b;
      off(k) = std::sqrt(4.0 * j * j * (j + b) * (j + b) / (t * t * (t + 1.0) * (t - 1.0)));
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver;
  solver.computeFromTridiagonal(diagonal, off, Eigen::ComputeEigenvectors);
  // μ0 = ∫_{−1}^{1} (1 + t)^β dt = 2^(β+1)/(β + 1); on [0, 1] with x^β the total is 1/(β + 1).
  const double mu0 = 1.0 / (beta + 1.0);
  GaussJacobiRule rule;
  rule.beta = beta;
  for (int i = 0; i < N; ++i) {
    rule.x[i] = (1.0 + solver.eigenvalues()(i)) / 2.0;
    const double v = solver.eigenvectors()(0, i);
    rule.w[i] = mu0 * v * v;
  }
  pad(rule);
  return rule;
}

const GaussJacobiRule& gauss_jacobi_rule(double beta) {
  thread_local GaussJacobiRule last = rule_from_table(0.0);
  if (last.beta != beta)
    last = beta >= 0.0 && beta <= tables::gauss_jacobi_beta_max ? rule_from_table(beta)
                                                                : gauss_jacobi_rule_by_eigensolve(beta);
  return last;
}

}  // namespace dutycycle
