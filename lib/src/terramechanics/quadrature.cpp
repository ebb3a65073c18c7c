#include "dutycycle/terramechanics/quadrature.hpp"

#include <cmath>
#include <string>

#include "dutycycle/core/error.hpp"

namespace dutycycle {
namespace {

FixedRule rule_from(const double* x, const double* w, int nodes, int max_nodes, const char* name) {
  if (nodes < 1 || nodes > max_nodes)
    throw Error(ExitCode::software, std::string(name) + ": " + std::to_string(nodes) +
                                        " nodes asked, tabulated are 1.." + std::to_string(max_nodes));
  const int offset = nodes * (nodes - 1) / 2;  // rules of 1, 2, ... nodes one after the other
  return {nodes, x + offset, w + offset};
}

}  // namespace

FixedRule gauss_legendre_rule(int nodes) {
  return rule_from(quadrature_tables::gauss_legendre_x, quadrature_tables::gauss_legendre_w, nodes,
                   max_gauss_legendre_nodes, "gauss_legendre_rule");
}

FixedRule gauss_log_rule(int nodes) {
  return rule_from(quadrature_tables::gauss_log_x, quadrature_tables::gauss_log_w, nodes, max_gauss_log_nodes,
                   "gauss_log_rule");
}

double series_argument(double beta) {
  return 2.0 * std::log1p(beta) / std::log1p(quadrature_tables::gauss_jacobi_beta_max) - 1.0;
}

double chebyshev_sum(const double* c, int terms, double t) {
  double b1 = 0.0, b2 = 0.0;
  for (int k = terms - 1; k >= 1; --k) {
    const double b0 = 2.0 * t * b1 - b2 + c[k];
    b2 = b1;
    b1 = b0;
  }
  return t * b1 - b2 + c[0];
}

}  // namespace dutycycle
